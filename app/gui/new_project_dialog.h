// File ▸ New project: a calibration, one video (or image folder) per camera in
// the calibration's order, the frame rate and offsets, and where to save the
// .chiro file. What `chiro project new` does; problems are shown in the dialog,
// which stays open to fix them.
#pragma once

#include <QDialog>
#include <QString>
#include <QStringList>

class QLabel;
class QLineEdit;
class QListWidget;
class QDoubleSpinBox;
class QRadioButton;

namespace chiro::gui {

class NewProjectDialog : public QDialog {
  Q_OBJECT

 public:
  explicit NewProjectDialog(QWidget* parent = nullptr);

  void SetCalibration(const QString& path);
  void AddSources(QStringList paths);  // sorted naturally (cam2 before cam10)
  void SetOutput(const QString& path);
  QString created_path() const { return created_; }
  QString error() const;

  void accept() override;  // creates the project, or shows why not

 private:
  void Browse(QLineEdit* field, bool save);
  void AddFromDialog();

  QLineEdit* calibration_;
  QRadioButton* videos_;
  QListWidget* sources_;
  QDoubleSpinBox* fps_;
  QLineEdit* offsets_;
  QLineEdit* output_;
  QLabel* error_;
  QString created_;
};

}  // namespace chiro::gui

// The estimator dock's "Labelling guidance" box: which prior predicts the joint angles for the grid's
// predictions (constant velocity, a periodic prior or a GPDM learned while labelling, or a GPDM file trained on
// another trial), and which one guides now (GuidancePrior::status()).
#pragma once

#include <QGroupBox>
#include <QPointer>

class QComboBox;
class QLabel;

namespace chiro::gui {

class WorkbenchDocument;

class GuidancePriorBox : public QGroupBox {
  Q_OBJECT

 public:
  explicit GuidancePriorBox(QWidget* parent = nullptr);
  void SetDocument(WorkbenchDocument* document);

  QComboBox* choice() const { return choice_; }
  QLabel* status() const { return status_; }

 private:
  void Chosen(int index);
  bool LoadGpdmFile();  // asks for a file; false when none was loaded
  void ShowMode();
  void ShowStatus();

  QPointer<WorkbenchDocument> document_;
  QComboBox* choice_;
  QLabel* status_;
};

}  // namespace chiro::gui

// The markers of the skeleton, each with its colour, group and how many cameras
// have it labelled this frame; the current marker is the selected row.
#pragma once

#include <QColor>
#include <QString>
#include <QTreeWidget>
#include <vector>

namespace chiro::widgets {

struct MarkerRow {
  QString name;
  int group = 0;
  QColor color;
};

struct MarkerStatus {
  int labelled = 0, untrackable = 0, predicted = 0, cameras = 0;
};

class MarkerList : public QTreeWidget {
  Q_OBJECT

 public:
  explicit MarkerList(QWidget* parent = nullptr);
  void SetMarkers(const std::vector<MarkerRow>& markers);
  void SetStatus(const std::vector<MarkerStatus>& status);
  void SetCurrentMarker(int marker);
  int current_marker() const;

 signals:
  void currentMarkerChanged(int marker);
};

}  // namespace chiro::widgets

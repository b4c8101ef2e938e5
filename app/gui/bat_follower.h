// View > Follow the bat: every tile zoomed and centred on the bat, frame after
// frame. The bat fills a few percent of a 720p tile; following it saves zooming
// 21 tiles by hand, and again as it flies on. The box is the one of the tile's
// labels and predictions (what its overlay shows) plus a margin. A tile the
// person zooms or pans is left alone until following is switched off and on.
// The zoom changes only when the bat outgrows the view or would fit much
// tighter, so the tiles do not breathe with every wing beat; the centre follows
// every frame.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <set>

#include "widgets/tile_overlay.h"

namespace chiro::widgets {
class CameraGrid;
}  // namespace chiro::widgets

namespace chiro::gui {

// The box of an overlay's labelled pixels and predictions, grown by the margin; nullopt: nothing to show.
std::optional<Eigen::AlignedBox2d> BatBox(const widgets::TileOverlay& overlay);

// The zoom to show, given the one shown and the one that fits the bat's box now.
double FollowZoom(double shown, double fitting);

class BatFollower {
 public:
  void SetOn(bool on);  // switching on makes every tile follow again
  bool on() const { return on_; }
  void LeaveAlone(int camera);  // the person zoomed or panned it
  bool left_alone(int camera) const { return left_alone_.count(camera) > 0; }
  // Every following tile onto the bat its overlay shows (nothing when off).
  void Follow(widgets::CameraGrid& grid) const;

 private:
  bool on_ = false;
  std::set<int> left_alone_;
};

}  // namespace chiro::gui

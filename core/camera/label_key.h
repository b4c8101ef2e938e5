// Which label: a frame, a marker (a point of PointTracks2d) and a camera.
//
// The order is (frame, marker, camera) everywhere, PointTracks2d's and DLTdv's
// column layout (point-major, then camera). Each index is its own type with an
// explicit constructor, so a swapped marker and camera does not compile.
#pragma once

#include <compare>

namespace chiro::camera {

template <typename Tag>
struct StrongIndex {
  constexpr StrongIndex() = default;
  constexpr explicit StrongIndex(int index) : value(index) {}
  auto operator<=>(const StrongIndex&) const = default;
  int value = 0;
};

using FrameIndex = StrongIndex<struct FrameTag>;
using MarkerIndex = StrongIndex<struct MarkerTag>;
using CameraIndex = StrongIndex<struct CameraTag>;

struct LabelKey {
  FrameIndex frame;
  MarkerIndex marker;
  CameraIndex camera;
  bool operator==(const LabelKey&) const = default;
};

}  // namespace chiro::camera

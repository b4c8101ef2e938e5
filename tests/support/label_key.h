// Tests name labels by plain numbers; the code takes typed indices (core/camera/label_key.h).
#pragma once

#include "core/camera/label_key.h"

namespace chiro::test {

inline camera::LabelKey Key(int frame, int marker, int camera) {
  return {camera::FrameIndex(frame), camera::MarkerIndex(marker), camera::CameraIndex(camera)};
}

}  // namespace chiro::test

// With realism off, the renderer draws exactly the pixels it drew before realism existed: the checksums below
// were computed by that renderer (commit "tests: checksums of today's rendered frames") and must not change.
#include <gtest/gtest.h>

#include <cstdint>

#include "core/kinematics/skeleton_file.h"
#include "core/synth/camera_rig.h"
#include "core/synth/flight.h"
#include "core/synth/flight_video.h"

namespace chiro::synth {
namespace {

// FNV-1a over the frame's bytes, row by row.
uint64_t Checksum(const cv::Mat& image) {
  uint64_t hash = 14695981039346656037ull;
  for (int r = 0; r < image.rows; ++r) {
    const uchar* row = image.ptr<uchar>(r);
    for (size_t i = 0; i < image.cols * image.elemSize(); ++i) hash = (hash ^ row[i]) * 1099511628211ull;
  }
  return hash;
}

struct Golden {
  int camera, frame;
  uint64_t checksum;
};

constexpr Golden kGolden[] = {
    {0, 0, 9228286791312081489ull}, {0, 11, 17769220202701872569ull}, {0, 23, 1331833771174632554ull},
    {9, 0, 9962170105853637259ull}, {9, 11, 4114366893068471924ull},  {9, 23, 6019238898755152852ull},
};

TEST(FlightVideoRealismOff, ReproducesThePixelsOfTheRendererBeforeRealism) {
  const kinematics::Skeleton& bat = kinematics::BuiltinBat();
  const std::vector<camera::Camera> cameras = MakeCameraRig({});
  const Flight flight = SynthesiseFlight(bat, {.seconds = 0.2});
  for (const Golden& g : kGolden) {
    const camera::Camera& camera = cameras[static_cast<size_t>(g.camera)];
    const VideoRenderOptions off = VideoRenderOptions::RealismOff();
    const unsigned seed = static_cast<unsigned>(g.frame);
    EXPECT_EQ(Checksum(RenderFlightFrame(bat, flight.q.row(g.frame).transpose(), camera, off, seed)), g.checksum)
        << camera.name() << " frame " << g.frame << ", one pose";
    EXPECT_EQ(Checksum(RenderFlightFrame(bat, flight, g.frame, 120, camera, off, seed)), g.checksum)
        << camera.name() << " frame " << g.frame << " of the flight";
  }
}

}  // namespace
}  // namespace chiro::synth

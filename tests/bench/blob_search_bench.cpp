// Google Benchmark: the blob search of auto-labelling on a rendered 720p frame (the demo's renderer, 34 markers),
// one gate per iteration, and one camera's whole settle (every marker's gate searched, then one assignment).
// The budget: a frame of 21 cameras x 34 markers in 50 ms, so well under 0.1 ms a gate.
//   build/bin/chiro_bench --benchmark_filter='BM_FindBlobs|BM_SettleCamera' --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <algorithm>

#include "core/kinematics/skeleton_file.h"
#include "core/math/assignment.h"
#include "core/math/confidence_ellipse.h"
#include "core/synth/camera_rig.h"
#include "core/synth/flight.h"
#include "core/synth/flight_video.h"
#include "core/synth/observations.h"
#include "core/video/blob_search.h"

namespace chiro {
namespace {

struct RenderedCamera {
  cv::Mat frame;
  std::vector<Eigen::Vector2d> predictions;  // the markers in the image, each 1 px off (a prediction error)
};

RenderedCamera RenderCamera() {
  const kinematics::Skeleton& bat = kinematics::BuiltinBat();
  const std::vector<camera::Camera> cameras = synth::MakeCameraRig({});
  const synth::Flight flight = synth::SynthesiseFlight(bat, {});
  const camera::PointTracks2d tracks = synth::ObserveFlight(bat, flight, cameras, {});
  RenderedCamera rendered;
  rendered.frame = synth::RenderFlightFrame(bat, flight.q.row(0).transpose(), cameras[0], {}, 1);
  for (int m = 0; m < tracks.num_points(); ++m) {
    const Eigen::Vector2d px = tracks.Get(camera::FrameIndex(0), camera::MarkerIndex(m), camera::CameraIndex(0));
    if (px.allFinite()) rendered.predictions.push_back(px + Eigen::Vector2d(0.8, -0.6));
  }
  return rendered;
}

// One gate per iteration, cycling through the camera's markers; the argument is the prediction's standard
// deviation in pixels (the 99% gate is 3 times that in radius; 20 and 60 are the filter unsure, as on its first
// frames or when it loses the wing).
void BM_FindBlobs(benchmark::State& state) {
  const RenderedCamera rendered = RenderCamera();
  const double sigma = static_cast<double>(state.range(0));
  const Eigen::Matrix2d gate = sigma * sigma * Eigen::Matrix2d::Identity();
  const double chi2 = math::ChiSquareTwoDof(0.99);
  size_t i = 0, found = 0;
  for (auto _ : state) {
    const std::vector<video::BlobCandidate> blobs =
        video::FindBlobs(rendered.frame, rendered.predictions[i], gate, chi2);
    found += blobs.size();
    if (++i == rendered.predictions.size()) i = 0;
  }
  state.counters["markers"] = static_cast<double>(rendered.predictions.size());
  state.counters["blobs_per_gate"] = static_cast<double>(found) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_FindBlobs)->Arg(2)->Arg(5)->Arg(20)->Arg(60)->Unit(benchmark::kMicrosecond);

// Every marker's gate searched, the accepted blobs pooled, and one assignment on Mahalanobis cost.
void BM_SettleCamera(benchmark::State& state) {
  const RenderedCamera rendered = RenderCamera();
  const double sigma = static_cast<double>(state.range(0));
  const Eigen::Matrix2d gate = sigma * sigma * Eigen::Matrix2d::Identity();
  const double chi2 = math::ChiSquareTwoDof(0.99);
  const size_t n = rendered.predictions.size();
  size_t columns = 0;
  for (auto _ : state) {
    std::vector<Eigen::Vector2d> blobs;
    for (const Eigen::Vector2d& c : rendered.predictions) {
      for (const video::BlobCandidate& b : video::FindBlobs(rendered.frame, c, gate, chi2)) {
        if (b.verdict != video::BlobVerdict::kAccepted) continue;
        // One blob seen from several gates is one column (its centroid differs by the gates' thresholds).
        const auto same = [&](const Eigen::Vector2d& x) { return (x - b.centroid_px).norm() < 1; };
        if (std::none_of(blobs.begin(), blobs.end(), same)) blobs.push_back(b.centroid_px);
      }
    }
    Eigen::MatrixXd cost(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(blobs.size()));
    for (size_t r = 0; r < n; ++r) {
      for (size_t c = 0; c < blobs.size(); ++c) {
        const double d2 = math::MahalanobisSquared(blobs[c] - rendered.predictions[r], gate);
        cost(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = d2 <= chi2 ? d2 : math::kForbidden;
      }
    }
    benchmark::DoNotOptimize(math::SolveAssignment(cost, chi2));
    columns = blobs.size();
  }
  state.counters["markers"] = static_cast<double>(n);
  state.counters["blobs"] = static_cast<double>(columns);
}
BENCHMARK(BM_SettleCamera)->Arg(2)->Arg(5)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace chiro

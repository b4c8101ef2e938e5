// Google Benchmark: the next-best click (core/labelling/next_best_click.h) on the annotator's scene, 21 cameras
// x 34 markers, the second frame before any click (every shown prediction a candidate), as the workbench calls
// it after every click; and its pair scores alone (ClickGains) on as many keys.
//   build/bin/chiro_bench --benchmark_filter='BM_SuggestNextClick|BM_ClickGains' --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <random>

#include "core/kinematics/skeleton_file.h"
#include "core/labelling/labelling_session.h"
#include "core/labelling/next_best_click.h"
#include "core/synth/camera_rig.h"
#include "core/synth/flight.h"
#include "core/synth/observations.h"

namespace chiro {
namespace {

void BM_SuggestNextClick(benchmark::State& state) {
  const kinematics::Skeleton& bat = kinematics::BuiltinBat();
  const std::vector<camera::Camera> cameras = synth::MakeCameraRig({});
  const camera::PointTracks2d truth = synth::ObserveFlight(bat, synth::SynthesiseFlight(bat, {}), cameras, {});
  labelling::LabellingSession session(bat, cameras, truth.num_frames(), {});
  session.BeginFrame(0);  // every visible marker clicked: the filter starts from this frame
  for (int m = 0; m < truth.num_points(); ++m) {
    for (int k = 0; k < truth.num_cameras; ++k) {
      const camera::LabelKey key{camera::FrameIndex(0), camera::MarkerIndex(m), camera::CameraIndex(k)};
      if (truth.Get(key).allFinite()) session.Click(key.marker, key.camera, truth.Get(key));
    }
  }
  session.EndFrame();
  session.BeginFrame(1);
  int candidates = 0;
  for (int m = 0; m < truth.num_points(); ++m)
    for (int k = 0; k < truth.num_cameras; ++k)
      candidates += session.prediction(camera::MarkerIndex(m), camera::CameraIndex(k)).shown;
  double gain = 0;
  for (auto _ : state) {
    const std::optional<labelling::ClickSuggestion> suggestion = labelling::SuggestNextClick(session);
    if (!suggestion) {
      state.SkipWithError("no suggestion: the filter did not start");
      break;
    }
    gain = suggestion->gain_nats;
  }
  state.counters["candidates"] = candidates;
  state.counters["gain_nats"] = gain;
}
BENCHMARK(BM_SuggestNextClick)->Unit(benchmark::kMillisecond);

// The pairs' mutual information alone: 714 slots (21 cameras x 34 markers), a random joint marker covariance.
void BM_ClickGains(benchmark::State& state) {
  const int markers = 34, cameras = 21;
  std::mt19937 rng(1);
  std::normal_distribution<double> normal;
  labelling::CandidateSlots candidates;
  const Eigen::MatrixXd root = Eigen::MatrixXd::NullaryExpr(3 * markers, 3 * markers, [&] { return normal(rng); });
  candidates.marker_cov = 1e-4 * root * root.transpose();
  for (int m = 0; m < markers; ++m) {
    for (int k = 0; k < cameras; ++k) {
      candidates.keys.emplace_back(camera::MarkerIndex(m), camera::CameraIndex(k));
      candidates.jacobians.push_back(camera::Matrix23d::NullaryExpr([&] { return 300 * normal(rng); }));
    }
  }
  for (auto _ : state) benchmark::DoNotOptimize(labelling::ClickGains(candidates, 1));
}
BENCHMARK(BM_ClickGains)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace chiro

// Google Benchmark: auto-labelling one frame of 21 cameras (the budget: 50 ms with the frames decoded),
// on the renderer's frames of the default flight and rig, after five frames labelled from the truth.
//   build/bin/chiro_bench --benchmark_filter=BM_AutoLabelFrame --benchmark_repetitions=5
// Time is wall-clock; CPU is the whole process's (the cameras are searched on every core).
#include <benchmark/benchmark.h>

#include "core/kinematics/skeleton_file.h"
#include "core/labelling/auto_label.h"
#include "core/synth/camera_rig.h"
#include "core/synth/flight.h"
#include "core/synth/flight_video.h"
#include "core/synth/observations.h"
#include "tests/support/labelling.h"

namespace chiro {
namespace {

// Arguments: the rig's distance from the bat in centimetres (250 is the default rig; nearer, the dots merge less),
// and the frame auto-labelled after all before it were labelled from the truth (the filter's predictions are wide
// on the first frames and settle after a wingbeat or so).
void BM_AutoLabelFrame(benchmark::State& state) {
  const kinematics::Skeleton& bat = kinematics::BuiltinBat();
  const std::vector<camera::Camera> cameras =
      synth::MakeCameraRig({.distance_m = static_cast<double>(state.range(0)) / 100});
  const synth::Flight flight = synth::SynthesiseFlight(bat, {.seconds = 0.3});
  const camera::PointTracks2d truth = synth::ObserveFlight(bat, flight, cameras, {});
  labelling::LabellingSession prepared(bat, cameras, truth.num_frames(), {});
  const int frame = static_cast<int>(state.range(1));
  for (int f = 0; f < frame; ++f) test::LabelFrameFromTruth(prepared, truth, f);
  prepared.BeginFrame(frame);
  std::vector<cv::Mat> images;
  for (size_t k = 0; k < cameras.size(); ++k)
    images.push_back(synth::RenderFlightFrame(bat, flight.q.row(frame).transpose(), cameras[k], {}, 5));
  double labelled = 0, rounds = 0, correction_ms = 0;
  for (auto _ : state) {
    state.PauseTiming();
    labelling::LabellingSession session = prepared;
    state.ResumeTiming();
    const labelling::AutoLabelResult result = labelling::AutoLabelFrame(session, images);
    labelled += result.labelled;
    rounds += result.rounds;
    correction_ms += result.correction_ms;
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["labelled"] = labelled / n;
  state.counters["rounds"] = rounds / n;
  state.counters["correction_ms"] = correction_ms / n;
}
BENCHMARK(BM_AutoLabelFrame)
    ->Args({250, 5})
    ->Args({250, 30})
    ->Args({120, 5})
    ->Args({120, 30})
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace chiro

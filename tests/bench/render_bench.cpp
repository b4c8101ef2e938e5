// Google Benchmark: one rendered 720p frame of the default rig's first camera (the flight's frames in turn), the
// renderer of chiro synth --video, the demo and the simulated annotator (21 cameras x 120 frames a run).
//   build/bin/chiro_bench --benchmark_filter='BM_RenderFrame' --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include "core/kinematics/skeleton_file.h"
#include "core/synth/camera_rig.h"
#include "core/synth/flight.h"
#include "core/synth/flight_video.h"

namespace chiro {
namespace {

// Argument 1: the default (GoPro-like) realism; 0: realism off, the renderer from before.
void BM_RenderFrame(benchmark::State& state) {
  const kinematics::Skeleton& bat = kinematics::BuiltinBat();
  const std::vector<camera::Camera> cameras = synth::MakeCameraRig({});
  const synth::Flight flight = synth::SynthesiseFlight(bat, {});
  const synth::VideoRenderOptions options =
      state.range(0) == 1 ? synth::VideoRenderOptions{} : synth::VideoRenderOptions::RealismOff();
  int f = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        synth::RenderFlightFrame(bat, flight, f, 120, cameras[0], options, static_cast<unsigned>(f)));
    f = (f + 1) % flight.num_frames();
  }
}
BENCHMARK(BM_RenderFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace chiro

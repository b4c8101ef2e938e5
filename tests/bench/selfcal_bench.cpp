// Google Benchmark: self-calibration (core/calib/self_calibration.h) on synthetic recordings, with the errors
// against the truth as counters (docs/calibration.md, "The solver").
//   demo_21x3000: the demo rig (21 cameras, 1280x720, f 700 px, the demo's barrel lens), 3000 frames;
//   rig_4x1125:   4 cameras of the same kind, 1125 frames (the size of MultiCamSelfCal's quick test);
//   _free_pp: the principal point estimated; _held_p1p2: p1 p2 held at 0; _sparse_schur: Ceres's SPARSE_SCHUR
//   in place of DENSE_SCHUR; _k1k2_lens: the demo lens without p1 p2 k3 (the solver's model).
// The light moves uniformly in a 2 m cube around the rig's target; 0.5 px noise per axis; seen wherever it is in
// the image (missing = 0) or also dropped at random (the argument: missing percent). Seeds: the second argument.
#include <benchmark/benchmark.h>

#include "core/calib/self_calibration.h"
#include "core/synth/camera_rig.h"
#include "tests/calib/light_scene.h"

namespace chiro {
namespace {

// lens_k1k2_only: the demo lens without its p1 p2 k3, i.e. inside the solver's model.
void BM_SelfCalibrate(benchmark::State& state, int cameras, int frames, bool free_principal_point, bool lens_k1k2_only,
                      bool free_tangential = true, calib::BundleSolver solver = calib::BundleSolver::kDenseSchur) {
  synth::RigOptions rig{.num_cameras = cameras};
  if (lens_k1k2_only) rig.distortion = {rig.distortion.k1, rig.distortion.k2};
  const test::LightScene scene =
      test::MakeLightScene(synth::MakeCameraRig(rig), {.frames = frames,
                                                       .noise_px = 0.5,
                                                       .missing_fraction = static_cast<double>(state.range(0)) / 100,
                                                       .seed = static_cast<unsigned>(state.range(1))});
  const calib::SelfCalOptions options{
      .estimate_tangential = free_tangential, .estimate_principal_point = free_principal_point, .solver = solver};
  std::optional<calib::SelfCalResult> result;
  for (auto _ : state) {
    auto solved = calib::SelfCalibrate(scene.points, options);
    if (!solved) {
      state.SkipWithError(solved.error().message.c_str());
      return;
    }
    result = std::move(solved).value();
  }
  const test::RigErrors errors = test::CompareRig(result->calibration, scene.cameras);
  state.counters["cameras"] = errors.cameras;
  state.counters["centre_max_mm"] = 1000 * errors.max_centre;
  state.counters["centre_median_mm"] = 1000 * errors.median_centre;
  state.counters["angle_max_deg"] = errors.max_angle_deg;
  state.counters["angle_median_deg"] = errors.median_angle_deg;
  state.counters["k1_max_rel"] = errors.max_k1_relative;
  state.counters["f_max_rel"] = errors.max_focal_relative;
  state.counters["rms_px"] = result->rms_px;
  state.counters["mean_px"] = result->mean_px;
  state.counters["points"] = static_cast<double>(result->points.cols());
  state.counters["observations"] = result->observations;
}

BENCHMARK_CAPTURE(BM_SelfCalibrate, demo_21x3000, 21, 3000, false, false)
    ->ArgsProduct({{0, 30}, {1, 2, 3}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_SelfCalibrate, demo_21x3000_free_pp, 21, 3000, true, false)
    ->Args({0, 1})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_SelfCalibrate, demo_21x3000_k1k2_lens, 21, 3000, false, true)
    ->ArgsProduct({{0}, {1, 2}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_SelfCalibrate, demo_21x3000_held_p1p2, 21, 3000, false, false, false)
    ->ArgsProduct({{0}, {1, 2}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_SelfCalibrate, demo_21x3000_sparse_schur, 21, 3000, false, false, true,
                  calib::BundleSolver::kSparseSchur)
    ->Args({0, 1})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_SelfCalibrate, rig_4x1125, 4, 1125, false, false)
    ->ArgsProduct({{0}, {1, 2, 3}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
}  // namespace chiro

// Google Benchmark: auto-labelling one frame of 21 cameras (the budget: 50 ms with the frames decoded),
// on the renderer's frames of the default flight and rig, after five frames labelled from the truth; and Track
// forward's frames as the demo starts it (BM_TrackForwardFromTheStart, its setup writes 21 videos: about 30 s).
//   build/bin/chiro_bench --benchmark_filter='BM_AutoLabelFrame|BM_TrackForward' --benchmark_repetitions=5
// Time is wall-clock; CPU is the whole process's (the cameras are searched on every core).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "core/kinematics/skeleton_file.h"
#include "core/labelling/auto_label.h"
#include "core/synth/camera_rig.h"
#include "core/synth/flight.h"
#include "core/synth/flight_video.h"
#include "core/synth/observations.h"
#include "core/util/check.h"
#include "core/video/frame_source.h"
#include "tests/support/labelling.h"

namespace chiro {
namespace {

// Every camera's first frames_wanted frames of the flight as the demo has them: written to H.264, decoded (BGR);
// [frame][camera].
std::vector<std::vector<cv::Mat>> DecodedDemoFrames(const kinematics::Skeleton& bat, const synth::Flight& flight,
                                                    const std::vector<camera::Camera>& cameras, double fps,
                                                    int frames_wanted) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "chiro-bench-demo-frames";
  std::filesystem::create_directories(folder);
  std::vector<std::vector<cv::Mat>> frames(static_cast<size_t>(frames_wanted));
  for (const camera::Camera& camera : cameras) {
    const std::string path = (folder / (camera.name() + ".mp4")).string();
    CHIRO_CHECK(synth::WriteFlightVideo(bat, flight, camera, fps, path), "the demo's video is written");
    auto video = video::VideoFileSource::Open(path);
    CHIRO_CHECK(video.ok(), "the demo's video opens");
    for (size_t f = 0; f < frames.size(); ++f) {
      cv::Mat image;
      CHIRO_CHECK((*video)->ReadInto(static_cast<int>(f), image).ok(), "the demo's video decodes");
      frames[f].push_back(image);
    }
  }
  std::filesystem::remove_all(folder);
  return frames;
}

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

// Track forward as the demo starts it: frames 0 and 1 labelled from the truth (put, then the filter started from
// them, as the workbench opens the demo), then frames 2 to 21 auto-labelled one after the other, each from the one
// before (doubtful proposals left unlabelled, as the person who presses T again leaves them). The frames are the
// demo's: rendered with motion at 120 fps, written to H.264 and decoded. The filter's first frames: its gates are at
// their widest here, unlike BM_AutoLabelFrame's frames after five labelled ones. Time is per frame.
void BM_TrackForwardFromTheStart(benchmark::State& state) {
  constexpr double kFps = 120;
  constexpr int kLabelled = 2, kTracked = 20;
  const kinematics::Skeleton& bat = kinematics::BuiltinBat();
  const std::vector<camera::Camera> cameras = synth::MakeCameraRig({});
  // The demo's whole flight: a shorter one flies elsewhere (it is centred on x = 0), and even its videos' first
  // frames (x264 plans a clip as a whole) made Track forward label 47 markers a frame, not 167.
  const synth::Flight flight = synth::SynthesiseFlight(bat, {.fps = kFps});
  const camera::PointTracks2d truth = synth::ObserveFlight(bat, flight, cameras, {});
  labelling::LabellingSession prepared(bat, cameras, truth.num_frames(), {});
  for (int f = 0; f < kLabelled; ++f)
    for (int m = 0; m < truth.num_points(); ++m)
      for (int k = 0; k < truth.num_cameras; ++k)
        if (const camera::LabelKey key{camera::FrameIndex(f), camera::MarkerIndex(m), camera::CameraIndex(k)};
            truth.Get(key).allFinite())
          prepared.Put(key, truth.Get(key), camera::LabelProvenance::kImported);
  prepared.StartFilterFromLabels();
  const std::vector<std::vector<cv::Mat>> images = DecodedDemoFrames(bat, flight, cameras, kFps, kLabelled + kTracked);
  double labelled = 0, doubtful = 0;
  for (auto _ : state) {
    state.PauseTiming();
    labelling::LabellingSession session = prepared;
    state.ResumeTiming();
    for (int f = kLabelled; f < kLabelled + kTracked; ++f) {
      session.BeginFrame(f);
      const labelling::AutoLabelResult result = labelling::AutoLabelFrame(session, images[static_cast<size_t>(f)]);
      session.EndFrame();
      labelled += result.labelled;
      doubtful += result.doubtful;
    }
  }
  const auto frames = static_cast<double>(state.iterations() * kTracked);
  state.counters["labelled"] = labelled / frames;
  state.counters["doubtful"] = doubtful / frames;
  state.counters["frames"] = kTracked;
}
BENCHMARK(BM_TrackForwardFromTheStart)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace chiro

// chiro bench video: the camera grid's decoding speed (step, playback, jump).
// chiro bench annotate is in bench_annotate_command.cpp.
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>

#include "app/cli/cli_support.h"
#include "core/util/text.h"
#include "core/video/frame_loader.h"

namespace chiro::cli {
namespace {

struct VideoBenchOptions {
  std::vector<std::string> videos;
  int steps = 60;
  int jumps = 10;
  size_t cache_mib = 2048;
  unsigned seed = 1;
  std::string json;
};

double MillisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The grid's decoding as the workbench does it: every camera's frame through
// the background loader, stepping forward (with prefetch) and jumping.
void RunVideo(const VideoBenchOptions& o) {
  std::vector<std::unique_ptr<video::FrameSource>> sources;
  int frames = std::numeric_limits<int>::max();
  for (const std::string& path : o.videos) {
    sources.push_back(OrThrow(video::VideoFileSource::Open(path)));
    frames = std::min(frames, sources.back()->frame_count());
  }
  // One stream decoded straight through: the decoder's own speed.
  auto single = OrThrow(video::VideoFileSource::Open(o.videos.front()));
  auto start = std::chrono::steady_clock::now();
  const int decoded = std::min(frames, 120);
  for (int f = 0; f < decoded; ++f) OrThrow(single->Read(f));
  const double single_fps = decoded / (MillisecondsSince(start) / 1e3);

  video::LoaderOptions loader_options;
  loader_options.cache_budget_bytes = o.cache_mib << 20;
  video::FrameLoader loader(std::move(sources), loader_options);
  std::vector<double> step_ms;
  loader.WaitForFrame(0);
  const int steps = std::min(o.steps, frames - 1);
  start = std::chrono::steady_clock::now();
  for (int f = 1; f <= steps; ++f) {
    const auto step = std::chrono::steady_clock::now();
    loader.WaitForFrame(f);
    step_ms.push_back(MillisecondsSince(step));
  }
  const double playback_fps = steps / (MillisecondsSince(start) / 1e3);
  std::mt19937 rng(o.seed);
  std::uniform_int_distribution<int> pick(0, frames - 1);
  std::vector<double> jump_ms;
  for (int j = 0; j < o.jumps; ++j) {
    const int frame = pick(rng);
    const auto jump = std::chrono::steady_clock::now();
    loader.WaitForFrame(frame);
    jump_ms.push_back(MillisecondsSince(jump));
  }
  std::vector<std::string> errors;
  for (const std::string& e : loader.errors())
    if (!e.empty()) errors.push_back(e);
  const nlohmann::json out = {{"cameras", o.videos.size()},
                              {"frames", frames},
                              {"single_stream_decode_fps", single_fps},
                              {"step_ms_median", Median(step_ms)},
                              {"step_ms_max", *std::max_element(step_ms.begin(), step_ms.end())},
                              {"playback_fps", playback_fps},
                              {"jump_ms_median", Median(jump_ms)},
                              {"jump_ms_max", *std::max_element(jump_ms.begin(), jump_ms.end())},
                              {"cache_mib", loader.cache().bytes() >> 20},
                              {"decode_errors", errors}};
  fmt::print("{}\n", out.dump(2));
  if (!o.json.empty()) OrThrow(util::WriteTextFile(o.json, out.dump(2) + "\n"));
}

}  // namespace

void AddBenchCommand(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks of the workbench's loops");
  bench->require_subcommand(1);
  AddBenchAnnotateCommand(*bench);

  auto v = std::make_shared<VideoBenchOptions>();
  CLI::App* video =
      bench->add_subcommand("video", "Decode, step and jump through one video per camera as the grid does");
  video->add_option("videos", v->videos, "One video per camera")->required()->check(CLI::ExistingFile);
  video->add_option("--steps", v->steps, "Frames to step forward")->capture_default_str()->check(CLI::PositiveNumber);
  video->add_option("--jumps", v->jumps, "Random jumps")->capture_default_str()->check(CLI::PositiveNumber);
  video->add_option("--cache-mib", v->cache_mib, "Frame cache budget")->capture_default_str();
  video->add_option("--seed", v->seed, "Random seed of the jumps")->capture_default_str();
  video->add_option("--json", v->json, "Write the figures as JSON");
  video->callback([v] { RunVideo(*v); });
}

}  // namespace chiro::cli

// The rendering's realism flags (docs/synth.md), shared by the commands that render flight videos:
//   --realism gopro|off, --dot-radius PX, --blur-scale X, --noise-grey G, --distractors N,
//   --moving-distractors N, --no-occlusion
// Each flag left out keeps the preset's value; --blur-scale multiplies the preset's exposure.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "core/synth/flight_video.h"

namespace chiro::cli {

struct RenderFlags {
  std::string realism = "gopro";
  std::optional<double> dot_radius_px, noise_grey;
  double blur_scale = 1;
  std::optional<int> distractors, moving_distractors;
  bool no_occlusion = false;
};

// needs: a flag the realism flags require (chiro synth's --video), or null.
void AddRenderFlags(CLI::App& command, RenderFlags& flags, CLI::Option* needs);

// The options the flags describe, checked: a bad value throws a CommandError naming its flag.
synth::VideoRenderOptions RenderOptionsFromFlags(const RenderFlags& flags);

}  // namespace chiro::cli

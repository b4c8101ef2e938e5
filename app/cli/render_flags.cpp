#include "app/cli/render_flags.h"

#include <cmath>

#include "app/cli/cli_support.h"

namespace chiro::cli {

void AddRenderFlags(CLI::App& command, RenderFlags& flags, CLI::Option* needs) {
  const auto require = [needs](CLI::Option* option) {
    if (needs) option->needs(needs);
  };
  require(command.add_option("--realism", flags.realism, "Rendering realism: gopro (GoPro-like footage) or off")
              ->capture_default_str());
  require(command.add_option("--dot-radius", flags.dot_radius_px,
                             "Marker dot radius in px at 2.5 m (gopro: 1.8, scaled by depth; off: 2.2)"));
  require(command.add_option("--blur-scale", flags.blur_scale, "Motion blur: times the preset's exposure (1/480 s)")
              ->capture_default_str());
  require(command.add_option("--noise-grey", flags.noise_grey, "Read noise, grey levels (gopro: 5, off: 4)"));
  require(command.add_option("--distractors", flags.distractors, "Static bright spots in each view (gopro: 4)"));
  require(command.add_option("--moving-distractors", flags.moving_distractors,
                             "Bright spots crossing each view (gopro: 2)"));
  require(command.add_flag("--no-occlusion", flags.no_occlusion, "Draw markers behind a membrane too"));
}

synth::VideoRenderOptions RenderOptionsFromFlags(const RenderFlags& flags) {
  if (flags.realism != "gopro" && flags.realism != "off") {
    throw CommandError("--realism must be gopro or off (is " + flags.realism + ")");
  }
  OrThrowFlags(util::CheckFields({{"blur_scale", flags.blur_scale >= 0 && std::isfinite(flags.blur_scale),
                                   "must be finite and not negative", flags.blur_scale}}),
               {{"blur_scale", "--blur-scale"}});
  synth::VideoRenderOptions options =
      flags.realism == "off" ? synth::VideoRenderOptions::RealismOff() : synth::VideoRenderOptions{};
  if (flags.dot_radius_px) options.marker_radius_px = *flags.dot_radius_px;
  if (flags.noise_grey) options.noise_grey = *flags.noise_grey;
  options.realism.exposure_s *= flags.blur_scale;
  if (flags.distractors) options.realism.static_distractors = *flags.distractors;
  if (flags.moving_distractors) options.realism.moving_distractors = *flags.moving_distractors;
  if (flags.no_occlusion) options.realism.occlusion = false;
  OrThrowFlags(options.Check(), {{"marker_radius_px", "--dot-radius"},
                                 {"noise_grey", "--noise-grey"},
                                 {"realism.static_distractors", "--distractors"},
                                 {"realism.moving_distractors", "--moving-distractors"}});
  return options;
}

}  // namespace chiro::cli

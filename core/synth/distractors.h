// Bright spots in a camera's background that look like markers (RenderRealism's distractors): static ones (lamps,
// reflections) and moving ones (dust, insects) crossing the image at a constant velocity, wrapping around at its
// edges. Where they are depends only on the seed and the camera's name, never on the frame, so a static spot stays
// put and a moving one moves on from frame to frame.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/camera/camera.h"
#include "core/synth/render_realism.h"

namespace chiro::synth {

struct Distractor {
  Eigen::Vector2d start_px;           // at time 0
  Eigen::Vector2d velocity_px_per_s;  // zero for a static one
  double radius_px = 0;
  double light_grey = 0;
};

// A seed of the camera's own (FNV-1a of its name, the same on every platform, mixed into seed), so cameras that
// share a seed still see different spots and noise.
unsigned CameraSeed(unsigned seed, const camera::Camera& camera);

// Sizes between 0.7 and 1.3 times marker_radius_px, lights between 0.6 and 1 times the markers'; static first.
std::vector<Distractor> MakeDistractors(const RenderRealism& realism, const camera::Camera& camera,
                                        double marker_radius_px, unsigned seed);

// The spot's centres over an exposure centred on t_s (kDotPathSpacingPx apart; one when it is still).
std::vector<Eigen::Vector2d> DistractorPath(const Distractor& distractor, double t_s, double exposure_s,
                                            camera::ImageSize size);

}  // namespace chiro::synth

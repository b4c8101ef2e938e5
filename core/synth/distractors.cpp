#include "core/synth/distractors.h"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "core/synth/dot_light.h"

namespace chiro::synth {
namespace {

double Wrap(double x, double period) { return x - period * std::floor(x / period); }

}  // namespace

unsigned CameraSeed(unsigned seed, const camera::Camera& camera) {
  uint32_t hash = 2166136261u;
  for (const char c : camera.name()) hash = (hash ^ static_cast<uint8_t>(c)) * 16777619u;
  return seed ^ hash;
}

std::vector<Distractor> MakeDistractors(const RenderRealism& realism, const camera::Camera& camera,
                                        double marker_radius_px, unsigned seed) {
  const camera::ImageSize size = camera.image_size();
  std::mt19937 random(CameraSeed(seed, camera));
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Distractor> distractors;
  const int count = realism.static_distractors + realism.moving_distractors;
  for (int i = 0; i < count; ++i) {
    Distractor d;
    d.start_px = {unit(random) * size.width - 0.5, unit(random) * size.height - 0.5};
    const double heading = 2 * std::numbers::pi * unit(random);
    if (i >= realism.static_distractors) {
      d.velocity_px_per_s = realism.distractor_speed_px_per_s * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    } else {
      d.velocity_px_per_s.setZero();
    }
    d.radius_px = marker_radius_px * (0.7 + 0.6 * unit(random));
    d.light_grey = realism.dot_light_grey * (0.6 + 0.4 * unit(random));
    distractors.push_back(d);
  }
  return distractors;
}

std::vector<Eigen::Vector2d> DistractorPath(const Distractor& distractor, double t_s, double exposure_s,
                                            camera::ImageSize size) {
  const Eigen::Vector2d unwrapped = distractor.start_px + t_s * distractor.velocity_px_per_s;
  // Wrapped as a whole, so a smear crossing the edge stays in one piece (and leaves the image there).
  const Eigen::Vector2d centre(Wrap(unwrapped.x() + 0.5, size.width) - 0.5,
                               Wrap(unwrapped.y() + 0.5, size.height) - 0.5);
  const Eigen::Vector2d smear = exposure_s * distractor.velocity_px_per_s;
  const int samples = 1 + static_cast<int>(std::ceil(smear.norm() / kDotPathSpacingPx));
  std::vector<Eigen::Vector2d> path;
  for (int s = 0; s < samples; ++s) {
    const double u = samples == 1 ? 0 : static_cast<double>(s) / (samples - 1) - 0.5;
    path.push_back(centre + u * smear);
  }
  return path;
}

}  // namespace chiro::synth

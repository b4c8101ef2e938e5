#include "core/synth/render_realism.h"

#include <cmath>

#include "core/util/field_check.h"

namespace chiro::synth {
namespace {

bool NonNegative(double x) { return x >= 0 && std::isfinite(x); }
bool Positive(double x) { return x > 0 && std::isfinite(x); }

}  // namespace

util::Status RenderRealism::Check() const {
  return util::CheckFields({
      {"reference_depth_m", NonNegative(reference_depth_m), "must be finite and not negative", reference_depth_m},
      {"dot_light_grey", Positive(dot_light_grey), "must be finite and positive", dot_light_grey},
      {"psf_sigma_px", Positive(psf_sigma_px), "must be finite and positive", psf_sigma_px},
      {"exposure_s", NonNegative(exposure_s), "must be finite and not negative", exposure_s},
      {"exposure_s", additive_dots || exposure_s == 0, "must be 0 when the dots are opaque (additive_dots off)",
       exposure_s},
      {"shot_noise_gain", NonNegative(shot_noise_gain), "must be finite and not negative", shot_noise_gain},
      {"static_distractors", static_distractors >= 0 && static_distractors <= 1000, "must be in [0, 1000]",
       static_distractors},
      {"moving_distractors", moving_distractors >= 0 && moving_distractors <= 1000, "must be in [0, 1000]",
       moving_distractors},
      {"distractor_speed_px_per_s", NonNegative(distractor_speed_px_per_s), "must be finite and not negative",
       distractor_speed_px_per_s},
  });
}

RenderRealism RenderRealism::Off() {
  return {.reference_depth_m = 0,
          .additive_dots = false,
          .exposure_s = 0,
          .sensor_noise = false,
          .shot_noise_gain = 0,
          .static_distractors = 0,
          .moving_distractors = 0,
          .occlusion = false};
}

}  // namespace chiro::synth

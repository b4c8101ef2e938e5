// How much a rendered flight video looks like GoPro footage (1280x720 at 120 fps, a wide lens, a lit flight
// tunnel) of a bat with painted white markers, rather than a clean drawing. docs/synth.md says why each default
// was chosen; RenderRealism::Off() is the clean drawing of before, to its exact pixels.
#pragma once

#include "core/util/expected.h"

namespace chiro::synth {

struct RenderRealism {
  // A dot has VideoRenderOptions::marker_radius_px at this depth and scales with reference / depth; 0: the same
  // radius at every depth.
  double reference_depth_m = 2.5;
  // Dots add their light to the image (so dots that meet merge into one brighter blob), with a soft edge (the
  // lens's and the demosaicing's blur); false: opaque discs painted over each other, without blur, as before.
  bool additive_dots = true;
  double dot_light_grey = 320;  // added at a still dot's centre; above 255 - background, the dot clips as paint does
  double psf_sigma_px = 0.6;    // of the Gaussian that softens a dot's edge
  // Motion blur: a dot is smeared along its path over the exposure, centred on the frame's time; 0: none.
  double exposure_s = 1.0 / 480;
  // Sensor noise on the finished image, read noise (VideoRenderOptions::noise_grey) and shot noise (variance
  // shot_noise_gain x grey level); false: noise in the background only, under the drawing, as before.
  bool sensor_noise = true;
  double shot_noise_gain = 0.1;
  // Bright spots behind the bat that look like markers: lamps and reflections that stay put, and specks (dust,
  // insects) that cross the image at distractor_speed_px_per_s, wrapping around at its edges.
  int static_distractors = 4;
  int moving_distractors = 2;
  double distractor_speed_px_per_s = 300;
  // A wing's membrane hides the markers behind it (not its own wing's): they are not drawn.
  bool occlusion = true;

  // Finite, non-negative numbers, a positive PSF and light, counts in [0, 1000], and motion blur only with
  // additive dots (an opaque disc cannot smear).
  util::Status Check() const;
  static RenderRealism Off();
};

}  // namespace chiro::synth

// The light of one bright dot (a marker, a distractor) added to an 8-bit image.
//
// The dot is a disc of radius r whose edge a Gaussian point spread of sigma softens:
//   brightness(d) = light * erfc((d - r) / (sqrt(2) sigma)) / 2   at distance d from its centre
// (the disc convolved with the Gaussian across its edge), averaged over the centres it passes during the exposure
// (equal weights: a smear keeps the still dot's total light, spread along the path). The light is added with
// saturation to every channel, so dots that meet add up into one brighter blob instead of hiding each other.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

namespace chiro::synth {

constexpr double kDotPathSpacingPx = 0.25;  // between the centres of a smear: finer than the pixels' sampling

// path_px: the dot's centres during the exposure (one for a still dot), pixel centres at integers; BGR image.
void AddDotLight(cv::Mat& bgr, const std::vector<Eigen::Vector2d>& path_px, double radius_px, double psf_sigma_px,
                 double light_grey);

}  // namespace chiro::synth

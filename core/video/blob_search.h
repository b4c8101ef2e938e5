// The image evidence for auto-labelling: every separate bright blob inside a prediction's gate.
//
// The search window is the gate's bounding box, (x - c)' S^-1 (x - c) <= chi2, grown by the radius of a disc of
// max_area pixels (so a blob whose centroid is just inside the gate is seen whole), clipped to the image. As in
// snapping (blob_centroid.h), the threshold lies a fraction of the way from the background to the peak:
//   median of the window + fraction * max(peak inside the gate - median, min_contrast)
// (the window's median stays the background where a large blob fills the gate; min_contrast keeps a flat,
// noisy gate from thresholding its own noise), and the connected components (8-neighbours) of the window's pixels
// above it are the blobs. A blob too large, cut off or too elongated is searched again at higher thresholds
// (threshold_levels of them, evenly from fraction towards the peak), so a marker on a bright bone, or two markers
// joined by a bright edge, come apart. Each blob whose centroid lies in the gate is a candidate, measured and
// checked; those that fail a check (at the last level they reached) are returned too, with the check they
// failed, so the caller can say why a proposal was dropped ("the only blob in the gate is too large").
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "core/util/expected.h"

namespace chiro::video {

struct BlobOptions {
  double fraction = 0.5;     // of the way from the background to the gate's peak: the threshold
  double min_contrast = 20;  // grey levels between a blob's peak and the window's median
  int min_area_px = 3;       // pixels above the threshold; 2 let sensor noise through (docs/video.md)
  int max_area_px = 200;
  double max_elongation = 6;  // ratio of the blob's second-moment eigenvalues (a 2:1 ellipse has 4)
  int threshold_levels = 4;   // 1: the first threshold only

  // fraction in [0, 1), a positive contrast, 1 <= min_area_px <= max_area_px, max_elongation >= 1,
  // threshold_levels in [1, 16].
  util::Status Check() const;
};

// What a candidate passed, or the first check it failed, in this order.
enum class BlobVerdict {
  kAccepted,
  kLowContrast,   // peak - median < min_contrast
  kTooSmall,      // area < min_area_px
  kTooLarge,      // area > max_area_px
  kCutOff,        // touches the search window's edge (or the image's): its extent and centroid are unknown
  kTooElongated,  // elongation > max_elongation: a line, a smear, two merged markers
};
const char* BlobVerdictName(BlobVerdict verdict);  // "accepted", "low contrast", ...

struct BlobCandidate {
  // Weighted by (grey - threshold)^2, the threshold of the level it was found at; pixel centres at integers,
  // top-left origin. Squared weights rise smoothly from the threshold, so a sampled dot aliases less: a
  // noise-free Gaussian dot of sigma 1.5 px is found to 0.012 px over sub-pixel positions, against 0.058 px with
  // snapping's linear weights.
  Eigen::Vector2d centroid_px;
  int area_px = 0;
  double elongation = 1;   // of the weighted second moments, each pixel a unit square (so a 1-px line is finite)
  double contrast = 0;     // peak - the window's median, grey levels
  double peak_grey = 0;    // its brightest pixel, grey levels
  double mahalanobis = 0;  // sqrt((x - c)' S^-1 (x - c)) of the centroid
  BlobVerdict verdict = BlobVerdict::kAccepted;
};

// The candidates in the gate, nearest (by Mahalanobis distance) first. None for an empty or non-BGR image, a
// non-finite centre, a gate covariance that is not positive definite, or fewer than 3 pixels in the gate.
// Options that fail Check() are the caller's bug.
std::vector<BlobCandidate> FindBlobs(const cv::Mat& bgr, const Eigen::Vector2d& centre_px,
                                     const Eigen::Matrix2d& gate_cov_px2, double chi2, const BlobOptions& options = {});

}  // namespace chiro::video

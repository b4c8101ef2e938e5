// Auto-labelling inside one camera (auto_label.h, steps 1-3 and 5): the blobs in every gate, one assignment of
// gates to blobs, and each kept pair's confidence.
//
// Costs are in units of negative log-likelihood relative to a blob at the gate's edge, 0.5 (d2 - chi2) for a blob
// at squared Mahalanobis distance d2, so gates of different sizes compare fairly and "no blob" costs
// kMissPenalty. Gates linked by a blob they share form a group; a kept pair's confidence is the logistic of how
// much worse the group's best assignment without that pair is (another marker taking the blob, the gate taking
// another blob, or the marker left without one). A lone gate with a lone blob is confident: the miss penalty
// outweighs any distance inside the gate. A blob is "inside" another marker when that marker's pixel lies within
// the blob's radius (of a disc of its area) plus kMergeMarginPx of its centroid.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "core/labelling/auto_label.h"

namespace chiro::labelling {

struct ProposalGate {
  MarkerIndex marker;
  Eigen::Vector2d centre_px;
  Eigen::Matrix2d cov_px2;  // the prediction's and the centroid's noise
};

struct MarkerInView {
  MarkerIndex marker;
  Eigen::Vector2d px;  // its label, or its prediction
};

// One proposal per gate, in the gates' order; status kLabelled (kept, confident), kDoubtful or kDropped.
// markers: every marker of the camera the caller knows a pixel of; one inside a kept blob that is not the gate's
// own makes the proposal doubtful (kMergedBlob).
std::vector<Proposal> ProposeInCamera(const cv::Mat& bgr, CameraIndex camera, const std::vector<ProposalGate>& gates,
                                      const std::vector<MarkerInView>& markers, const AutoLabelOptions& options,
                                      int round);

}  // namespace chiro::labelling

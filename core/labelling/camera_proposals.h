// Auto-labelling inside one camera (auto_label.h, steps 1-3 and 5): the blobs in every gate, one assignment of
// gates to blobs, and each kept pair's confidence.
//
// Costs are in units of negative log-likelihood relative to a blob at the gate's edge, 0.5 (d2 - chi2) for a blob
// at squared Mahalanobis distance d2, so gates of different sizes compare fairly and "no blob" costs
// kMissPenalty. Gates linked by a blob they share form a group; a kept pair's confidence is the logistic of how
// much worse the group's best assignment without that pair is (another marker taking the blob, the gate taking
// another blob, or the marker left without one). A lone gate with a lone blob is confident: the miss penalty
// outweighs any distance inside the gate. A marker is "inside" a blob when its pixel lies within the blob's radius
// (of a disc of its area) plus kMergeMarginPx of its centroid.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "core/labelling/auto_label.h"

namespace chiro::labelling {

struct ProposalGate {
  MarkerIndex marker;
  Eigen::Vector2d centre_px;
  Eigen::Matrix2d cov_px2;  // the prediction's and the centroid's noise
  // false: a competitor only (a marker not searched this round); it may claim the blobs the searched gates found,
  // so a marker does not take another's blob unopposed, but gets no proposal.
  bool searched = true;
};

struct MarkerInView {
  MarkerIndex marker;
  Eigen::Vector2d px;  // its label, or its prediction
};

// A blob accepted in one camera's frame. How bright a dot is there (the median blob's peak) is judged from every
// blob the frame's rounds found in the camera, not only from the few a late round searches for.
struct SeenBlob {
  Eigen::Vector2d px;
  double peak_grey = 0;
};

// The least grey level a painted dot's brightest pixel reaches in this camera: a share of the median peak of the
// blobs seen there (dots clip, or nearly, however blurred); nullopt when too few blobs to tell.
std::optional<double> PaintGrey(const std::vector<SeenBlob>& seen);

// One proposal per searched gate, in the gates' order; status kLabelled (kept, confident), kDoubtful or kDropped.
// markers: every marker of the camera the caller knows a pixel of. A kept blob with another of them inside, or
// much more elongated than a single dot, is two dots merged: its centroid belongs to neither, so the proposal is
// dropped (kMergedBlob) and the marker's prediction stands. A kept blob much fainter than a dot is doubtful
// (kFaintBlob). seen: the blobs of this camera's earlier rounds on this frame, to which this round's are added
// (nullptr: this round's blobs alone).
std::vector<Proposal> ProposeInCamera(const cv::Mat& bgr, CameraIndex camera, const std::vector<ProposalGate>& gates,
                                      const std::vector<MarkerInView>& markers, const AutoLabelOptions& options,
                                      int round, std::vector<SeenBlob>* seen = nullptr);

}  // namespace chiro::labelling

// Auto-labelling one frame from image evidence, gated, assigned and checked by the skeleton filter.
//
// For every marker and camera without a label whose prediction is shown:
//   1. the gate: the prediction's covariance plus the centroid's own noise, at gate_probability (chi-square,
//      2 degrees of freedom); a reprojected prediction (no covariance yet) gets a disc of reprojection_gate_px;
//   2. the evidence: the bright blobs inside it (video::FindBlobs); a blob seen from several gates is one blob;
//   3. contention inside a camera: one global assignment of predictions to blobs on squared Mahalanobis cost
//      plus, between gates claiming the same blobs, the log of their areas (d^2 + ln|S|: a sharp prediction's
//      marker is likelier than a wide one's at the same distance), with "no blob" costing the gate itself;
//   4. the cross-view check: per marker, the cameras' centroids (and its labels) are triangulated, and the camera
//      whose centroid lies furthest from the point seen by the others, beyond cross_view_probability of
//      chi-square on cross_view_noise_px, is dropped, again until the rest agree;
//   5. the confidence of a kept proposal: its likelihood against every other explanation of the same evidence
//      (another blob in its gate, another marker's gate holding its blob), so two markers sharing one blob, or
//      one gate holding two, are doubtful; so is a blob further out in its gate than max_confident_mahalanobis. The
//      markers not searched in a round compete for the blobs found, so an inner marker does not take a wing marker's
//      blob unopposed. A blob with another marker's label or prediction inside it, or much more elongated than one dot,
//      is two dots merged, with a centroid between them: no proposal (kMergedBlob), the prediction stands;
//   6. the filter corrects the frame with the confident proposals (provenance kAuto, one PutFrameLabels), and the
//      search runs again for the markers still unlabelled whose gates moved (by a quarter of their standard
//      deviation, or shrunk by a third in area).
// The rounds go group by group, root to tips, as the ISC filter does: round g searches the markers of groups 1 to
// g, so the wing's gates are searched after the body's labels have shrunk them (on the default flight at 1.2 m,
// 30 frames in, the median gate of the outer groups falls from 12 px to 1.3 px: a fifth of the search's time).
// Groups whose predictions are already narrow (median standard deviation 2 px) join the round before them. Then
// final_rounds more over every group, while the last one labelled something.
// After the rounds, a marker the filter's pose puts behind the other wing's membrane (wing_occlusion.h) whose
// gate holds no blob of its own (none, none that passed the checks, or only other markers') is proposed hidden
// (kHidden, stored as kUntrackable) when min_sure_hidden_share of the prediction's sigma points agree: otherwise its
// shown prediction would be accepted with the rest. When only min_hidden_share of them agree, the proposal is
// doubtful (kBehindWing, no pixel): a person accepts it as hidden or labels the dot. So is a sure one whose
// predicted pixel is as bright as the camera's dots (kHiddenOnPaint): a visible marker merged into a
// neighbour's dot makes no blob of its own either, but its pixel is paint.
// Doubtful proposals are not labels: the caller shows them apart and a person accepts (Put kAuto) or corrects them.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <opencv2/core.hpp>
#include <vector>

#include "core/labelling/labelling_session.h"
#include "core/util/expected.h"
#include "core/video/blob_search.h"

namespace chiro::labelling {

struct AutoLabelOptions {
  double gate_probability = 0.99;
  double centroid_noise_px = 0.5;         // a blob centroid's error, standard deviation per coordinate
  double reprojection_gate_px = 8;        // gate radius where the prediction is a reprojection
  double cross_view_noise_px = 1.0;       // a centroid's residual against the point the other views see
  double cross_view_probability = 0.999;  // beyond it a camera is an outlier
  double min_confidence = 0.9;            // below it a proposal is doubtful
  // A kept blob further out in its gate than this (Mahalanobis, standard deviations) is doubtful: the gates are
  // wide, and on realistic frames (bench annotate --video, GPDM, seeds 1-3) 112 of the 219 kept blobs beyond 2
  // were wrong, against 49 of the other 63061.
  double max_confident_mahalanobis = 2.0;
  int final_rounds = 1;  // searches of every group after the group-by-group rounds
  int threads = 0;       // cameras searched at once; 0: one per core
  // Frames after the filter's start whose proposals are all doubtful: its first predictions come from one pose
  // without a velocity, and a wing marker may take a neighbour's blob in every camera alike, which no check sees
  // (on the default flight, 42 of 43 wrong kept proposals of 36 frames were on the first frame after the start).
  int settle_frames = 2;
  // A marker is proposed hidden when at least this share of the prediction's sigma points put it behind the
  // other wing (and its gate holds no blob of its own); doubtful below min_sure_hidden_share. On the realistic
  // rendering (bench annotate --video, GPDM, seeds 1 and 2), the visible markers proposed hidden at 0.9 were 63
  // of 1440 (most with a share below 0.99: the filter too sure of the other wing's pose), against 13 of 956 at
  // 0.99.
  double min_hidden_share = 0.9;
  double min_sure_hidden_share = 0.99;
  // false: footage where markers show through the membranes (or are painted on both sides): nothing is proposed
  // hidden, and a wrong hidden proposal would cost a click each.
  bool wings_hide_markers = true;
  video::BlobOptions blobs;

  // Probabilities in (0, 1), positive noises and gate, min_confidence and min_hidden_share in [0, 1],
  // min_sure_hidden_share in [min_hidden_share, 1], a positive
  // max_confident_mahalanobis, final_rounds, threads and settle_frames >= 0, the blobs' own.
  util::Status Check() const;
};

enum class ProposalStatus {
  kLabelled,  // kept with confidence: stored as a kAuto label
  kDoubtful,  // found but not trusted: shown for a person to check
  kDropped,   // nothing to propose (no usable blob in the gate)
  kHidden,    // proposed not visible: the wing hides it and the gate holds no blob of its own (stored kUntrackable)
};
const char* ProposalStatusName(ProposalStatus status);  // "labelled", "doubtful", "dropped", "hidden"

enum class ProposalReason {
  kClearBlob,         // one blob, nothing else explains it
  kSharedBlob,        // another marker's gate holds the same blob
  kCrowdedGate,       // another blob in the gate is nearly as likely
  kFarInGate,         // the blob lies far out in the gate (max_confident_mahalanobis): likely not the marker
  kFaintBlob,         // the blob is much fainter than the camera's other blobs: a bone or a fold, not paint
  kMergedBlob,        // the blob is two dots merged (dropped: its centroid is neither's)
  kCrossViewOutlier,  // the other views put the marker elsewhere
  kFilterSettling,    // a clear blob, but the filter has only just started (settle_frames)
  kNoBlob,            // no blob in the gate
  kBlobRejected,      // the gate's blobs all failed a check (blob_verdict says which)
  kBlobTaken,         // the gate's blobs went to other markers
  kBehindWing,        // the filter's pose puts it behind the other wing: hidden, or doubtful (ProposesHidden)
  kHiddenOnPaint,     // behind the other wing, but its pixel is as bright as a dot: doubtful (ProposesHidden)
};
const char* ProposalReasonText(ProposalReason reason);  // a phrase for the status bar: "another marker's gate ..."

struct Proposal {
  MarkerIndex marker;
  CameraIndex camera;
  Eigen::Vector2d px = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());  // NaN when dropped
  Eigen::Vector2d predicted_px = Eigen::Vector2d::Zero();
  double confidence = 0;     // in [0, 1]; 0 when dropped
  double mahalanobis = 0;    // of the centroid in the prediction's gate
  double cross_view_px = 0;  // residual against the point the other views see (0: fewer than 3 views)
  ProposalStatus status = ProposalStatus::kDropped;
  ProposalReason reason = ProposalReason::kNoBlob;
  video::BlobVerdict blob_verdict = video::BlobVerdict::kAccepted;  // with kBlobRejected: the nearest blob's
  int round = 1;                                                    // the search that made it
};

// Whether the proposal is that the marker does not show: kHidden, or doubtful behind a wing (no pixel;
// its prediction at predicted_px). Accepting it marks the slot untrackable.
bool ProposesHidden(const Proposal& p);
// Where a proposal is shown: its blob, or its prediction when it proposes the marker hidden.
Eigen::Vector2d ShownAt(const Proposal& p);

struct AutoLabelResult {
  // One per (marker, camera) searched, its last search's outcome, by marker then camera.
  std::vector<Proposal> proposals;
  int labelled = 0, doubtful = 0, dropped = 0, hidden = 0;
  int rounds = 0;
  double ms = 0;
  double correction_ms = 0;  // of ms: the filter's corrections with the kept proposals
  bool guided = false;       // false: no shown prediction to search from (BeginFrame first; or nothing labelled yet)

  // The doubtful proposals, most doubtful (lowest confidence) first: the order N jumps through.
  std::vector<const Proposal*> DoubtOrder() const;
};

// images[k]: camera k's decoded frame (BGR) of session.frame(); an empty Mat leaves that camera unsearched.
// The labelled proposals are in the session when it returns (provenance kAuto).
AutoLabelResult AutoLabelFrame(LabellingSession& session, const std::vector<cv::Mat>& images,
                               const AutoLabelOptions& options = {});

}  // namespace chiro::labelling

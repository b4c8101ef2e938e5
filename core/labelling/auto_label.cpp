#include "core/labelling/auto_label.h"

#include <algorithm>
#include <chrono>

#include "core/labelling/camera_proposals.h"
#include "core/labelling/cross_view_check.h"
#include "core/labelling/label_policy.h"
#include "core/math/confidence_ellipse.h"
#include "core/util/check.h"
#include "core/util/field_check.h"

namespace chiro::labelling {
namespace {

bool InOpenUnit(double p) { return p > 0 && p < 1; }

// Where every marker is in one camera, as far as the session knows: its label, or else its shown prediction.
std::vector<MarkerInView> MarkersInView(const LabellingSession& session, int camera) {
  std::vector<MarkerInView> markers;
  for (int m = 0; m < session.labels().num_points(); ++m) {
    const MarkerIndex marker(m);
    const Eigen::Vector2d label = session.labels().Get(camera::FrameIndex(session.frame()), marker, CameraIndex(camera));
    const Prediction& p = session.prediction(marker, CameraIndex(camera));
    if (label.allFinite()) markers.push_back({marker, label});
    else if (p.shown && !session.provenance(marker, CameraIndex(camera))) markers.push_back({marker, p.mean_px});
  }
  return markers;
}

// The gates of one camera: every unlabelled marker with a shown prediction.
std::vector<ProposalGate> CameraGates(const LabellingSession& session, int camera, const AutoLabelOptions& options) {
  const double chi2 = math::ChiSquareTwoDof(options.gate_probability);
  const double centroid_var = options.centroid_noise_px * options.centroid_noise_px;
  std::vector<ProposalGate> gates;
  for (int m = 0; m < session.labels().num_points(); ++m) {
    const MarkerIndex marker(m);
    const Prediction& p = session.prediction(marker, CameraIndex(camera));
    if (!p.shown || session.provenance(marker, CameraIndex(camera))) continue;
    const Eigen::Matrix2d cov =
        HasEllipse(p) ? Eigen::Matrix2d(p.cov_px2 + centroid_var * Eigen::Matrix2d::Identity())
                      : Eigen::Matrix2d(options.reprojection_gate_px * options.reprojection_gate_px / chi2 *
                                        Eigen::Matrix2d::Identity());
    gates.push_back({marker, p.mean_px, cov});
  }
  return gates;
}

std::vector<Proposal> SearchAllCameras(const LabellingSession& session, const std::vector<cv::Mat>& images,
                                       const AutoLabelOptions& options, int round) {
  std::vector<Proposal> found;
  for (size_t k = 0; k < images.size(); ++k) {
    if (images[k].empty()) continue;
    const std::vector<ProposalGate> gates = CameraGates(session, static_cast<int>(k), options);
    if (gates.empty()) continue;
    std::vector<Proposal> in_camera = ProposeInCamera(images[k], CameraIndex(static_cast<int>(k)), gates,
                                                      MarkersInView(session, static_cast<int>(k)), options, round);
    found.insert(found.end(), in_camera.begin(), in_camera.end());
  }
  return found;
}

// Each marker's proposals with a pixel against its labels of the frame.
void CheckRound(const LabellingSession& session, std::vector<Proposal>& found, const AutoLabelOptions& options) {
  const int frame = session.frame();
  for (int m = 0; m < session.labels().num_points(); ++m) {
    std::vector<Proposal*> proposals;
    for (Proposal& p : found)
      if (p.marker.value == m && p.status != ProposalStatus::kDropped) proposals.push_back(&p);
    if (proposals.empty()) continue;
    std::vector<camera::PixelObservation> labels;
    for (int k = 0; k < session.labels().num_cameras; ++k) {
      const Eigen::Vector2d px = session.labels().Get(camera::FrameIndex(frame), MarkerIndex(m), CameraIndex(k));
      if (px.allFinite()) labels.push_back({k, px});
    }
    CheckAcrossViews(session.cameras(), labels, proposals, options);
  }
}

}  // namespace

util::Status AutoLabelOptions::Check() const {
  const util::Status own = util::CheckFields({
      {"gate_probability", InOpenUnit(gate_probability), "must be in (0, 1)", gate_probability},
      {"centroid_noise_px", centroid_noise_px > 0 && std::isfinite(centroid_noise_px), "must be positive",
       centroid_noise_px},
      {"reprojection_gate_px", reprojection_gate_px > 0 && std::isfinite(reprojection_gate_px), "must be positive",
       reprojection_gate_px},
      {"cross_view_noise_px", cross_view_noise_px > 0 && std::isfinite(cross_view_noise_px), "must be positive",
       cross_view_noise_px},
      {"cross_view_probability", InOpenUnit(cross_view_probability), "must be in (0, 1)", cross_view_probability},
      {"min_confidence", min_confidence >= 0 && min_confidence <= 1, "must be in [0, 1]", min_confidence},
      {"max_rounds", max_rounds >= 1, "must be at least 1", max_rounds},
  });
  if (!own) return own;
  return util::CheckMember("blobs", blobs.Check());
}

const char* ProposalStatusName(ProposalStatus status) {
  switch (status) {
    case ProposalStatus::kLabelled: return "labelled";
    case ProposalStatus::kDoubtful: return "doubtful";
    case ProposalStatus::kDropped: return "dropped";
  }
  return "?";
}

const char* ProposalReasonText(ProposalReason reason) {
  switch (reason) {
    case ProposalReason::kClearBlob: return "one clear blob";
    case ProposalReason::kSharedBlob: return "another marker's gate holds the same blob";
    case ProposalReason::kCrowdedGate: return "another blob in the gate is nearly as likely";
    case ProposalReason::kMergedBlob: return "another marker lies inside the blob: their dots may have merged";
    case ProposalReason::kCrossViewOutlier: return "the other cameras see the marker elsewhere";
    case ProposalReason::kNoBlob: return "no blob in the gate";
    case ProposalReason::kBlobRejected: return "the blobs in the gate failed the blob checks";
    case ProposalReason::kBlobTaken: return "the blobs in the gate went to other markers";
  }
  return "?";
}

std::vector<const Proposal*> AutoLabelResult::DoubtOrder() const {
  std::vector<const Proposal*> order;
  for (const Proposal& p : proposals)
    if (p.status == ProposalStatus::kDoubtful) order.push_back(&p);
  std::stable_sort(order.begin(), order.end(),
                   [](const Proposal* a, const Proposal* b) { return a->confidence < b->confidence; });
  return order;
}

AutoLabelResult AutoLabelFrame(LabellingSession& session, const std::vector<cv::Mat>& images,
                               const AutoLabelOptions& options) {
  CHIRO_CHECK_OPTIONS(options);
  CHIRO_CHECK(images.size() == session.cameras().size(), "one image per camera");
  CHIRO_CHECK(session.frame() >= 0, "BeginFrame first");
  const auto start = std::chrono::steady_clock::now();
  const int cameras = static_cast<int>(images.size());
  std::vector<std::optional<Proposal>> last(static_cast<size_t>(session.labels().num_points() * cameras));
  AutoLabelResult result;
  for (int round = 1; round <= options.max_rounds; ++round) {
    std::vector<Proposal> found = SearchAllCameras(session, images, options, round);
    if (found.empty()) break;
    CheckRound(session, found, options);
    std::vector<FrameLabel> labels;
    for (const Proposal& p : found) {
      last[static_cast<size_t>(p.marker.value * cameras + p.camera.value)] = p;
      if (p.status == ProposalStatus::kLabelled) labels.push_back({p.marker, p.camera, p.px, LabelProvenance::kAuto});
    }
    result.rounds = round;
    result.guided = true;
    session.PutFrameLabels(labels);
    if (labels.empty()) break;
  }
  for (const std::optional<Proposal>& p : last) {
    if (!p) continue;
    result.proposals.push_back(*p);
    result.labelled += p->status == ProposalStatus::kLabelled;
    result.doubtful += p->status == ProposalStatus::kDoubtful;
    result.dropped += p->status == ProposalStatus::kDropped;
  }
  result.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace chiro::labelling

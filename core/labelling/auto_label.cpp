#include "core/labelling/auto_label.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "core/kinematics/forward_kinematics.h"
#include "core/labelling/camera_proposals.h"
#include "core/labelling/cross_view_check.h"
#include "core/labelling/label_policy.h"
#include "core/labelling/wing_occlusion.h"
#include "core/math/confidence_ellipse.h"
#include "core/util/check.h"
#include "core/util/field_check.h"
#include "core/util/parallel_for.h"
#include "core/util/statistics.h"
#include "core/video/grey_level.h"

namespace chiro::labelling {
namespace {

bool InOpenUnit(double p) { return p > 0 && p < 1; }

// A group whose predictions' median standard deviation is at most this is searched with the groups before it.
constexpr double kNarrowPredictionPx = 2;

// Where every marker is in one camera, as far as the session knows: its label, or else its shown prediction.
std::vector<MarkerInView> MarkersInView(const LabellingSession& session, int camera) {
  std::vector<MarkerInView> markers;
  for (int m = 0; m < session.labels().num_points(); ++m) {
    const MarkerIndex marker(m);
    const Eigen::Vector2d label =
        session.labels().Get(camera::FrameIndex(session.frame()), marker, CameraIndex(camera));
    const Prediction& p = session.prediction(marker, CameraIndex(camera));
    if (label.allFinite()) markers.push_back({marker, label});
    else if (p.shown && !session.provenance(marker, CameraIndex(camera))) markers.push_back({marker, p.mean_px});
  }
  return markers;
}

// A gate searched again only when the filter's correction moved it: its centre by a quarter of its standard
// deviation, or its area shrunk by a third; a smaller step rarely changes what the gate holds.
bool Moved(const ProposalGate& now, const std::optional<ProposalGate>& before) {
  if (!before) return true;
  return math::MahalanobisSquared(now.centre_px - before->centre_px, before->cov_px2) > 0.25 * 0.25 ||
         now.cov_px2.determinant() < (2.0 / 3) * (2.0 / 3) * before->cov_px2.determinant();
}

// The gates of one camera: every unlabelled marker with a shown prediction. Searched are those of the groups up to
// max_group whose gate moved since it was last searched (searched: per slot, marker * cameras + camera); the
// others compete for the blobs found.
std::vector<ProposalGate> CameraGates(const LabellingSession& session, int camera, const AutoLabelOptions& options,
                                      const std::vector<int>& group_of_marker, int max_group,
                                      const std::vector<std::optional<ProposalGate>>& searched) {
  const double chi2 = math::ChiSquareTwoDof(options.gate_probability);
  const double centroid_var = options.centroid_noise_px * options.centroid_noise_px;
  std::vector<ProposalGate> gates;
  for (int m = 0; m < session.labels().num_points(); ++m) {
    const MarkerIndex marker(m);
    const Prediction& p = session.prediction(marker, CameraIndex(camera));
    if (!p.shown || session.provenance(marker, CameraIndex(camera))) continue;
    const Eigen::Matrix2d cov = HasEllipse(p)
                                    ? Eigen::Matrix2d(p.cov_px2 + centroid_var * Eigen::Matrix2d::Identity())
                                    : Eigen::Matrix2d(options.reprojection_gate_px * options.reprojection_gate_px /
                                                      chi2 * Eigen::Matrix2d::Identity());
    ProposalGate gate{marker, p.mean_px, cov};
    gate.searched = group_of_marker[static_cast<size_t>(m)] <= max_group &&
                    Moved(gate, searched[static_cast<size_t>(m * session.labels().num_cameras + camera)]);
    gates.push_back(gate);
  }
  return gates;
}

struct Round {
  int number = 1;
  int max_group = 1;
};

// Every camera searched on its own thread (the session is only read).
std::vector<Proposal> SearchAllCameras(const LabellingSession& session, const std::vector<cv::Mat>& images,
                                       const AutoLabelOptions& options, const Round& round,
                                       const std::vector<int>& group_of_marker,
                                       std::vector<std::optional<ProposalGate>>& searched,
                                       std::vector<std::vector<SeenBlob>>& seen_blobs) {
  std::vector<std::vector<Proposal>> per_camera(images.size());
  util::ParallelFor(images.size(), options.threads, [&](size_t k) {
    if (images[k].empty()) return;
    const std::vector<ProposalGate> gates =
        CameraGates(session, static_cast<int>(k), options, group_of_marker, round.max_group, searched);
    bool any = false;
    for (const ProposalGate& gate : gates) {
      if (!gate.searched) continue;
      searched[static_cast<size_t>(gate.marker.value) * images.size() + k] = gate;
      any = true;
    }
    if (!any) return;
    per_camera[k] = ProposeInCamera(images[k], CameraIndex(static_cast<int>(k)), gates,
                                    MarkersInView(session, static_cast<int>(k)), options, round.number, &seen_blobs[k]);
  });
  std::vector<Proposal> found;
  for (const std::vector<Proposal>& in_camera : per_camera)
    found.insert(found.end(), in_camera.begin(), in_camera.end());
  return found;
}

// Kept proposals of the frames right after the filter's start are doubtful.
void DoubtWhileSettling(const LabellingSession& session, std::vector<Proposal>& found,
                        const AutoLabelOptions& options) {
  const bool settling = session.filter_running() && session.frame() > session.filter_start_frame() &&
                        session.frame() <= session.filter_start_frame() + options.settle_frames;
  if (!settling) return;
  for (Proposal& p : found) {
    if (p.status != ProposalStatus::kLabelled) continue;
    p.status = ProposalStatus::kDoubtful;
    p.reason = ProposalReason::kFilterSettling;
  }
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

// The median standard deviation of a group's unlabelled shown predictions (the larger axis, px); 0 when none.
double MedianPredictionSd(const LabellingSession& session, const std::vector<int>& group_of_marker, int group) {
  std::vector<double> sd;
  for (int m = 0; m < session.labels().num_points(); ++m) {
    if (group_of_marker[static_cast<size_t>(m)] != group) continue;
    for (int k = 0; k < session.labels().num_cameras; ++k) {
      const Prediction& p = session.prediction(MarkerIndex(m), CameraIndex(k));
      if (!p.shown || session.provenance(MarkerIndex(m), CameraIndex(k)) || !HasEllipse(p)) continue;
      sd.push_back(std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(p.cov_px2).eigenvalues().maxCoeff()));
    }
  }
  return sd.empty() ? 0 : util::Median(std::move(sd));
}

// The last group the next round searches: the one after `previous`, and those after it whose predictions are
// already narrow: another correction first would hardly shrink their gates, and costs a filter update.
int NextMaxGroup(const LabellingSession& session, const std::vector<int>& group_of_marker, int previous) {
  int max_group = previous + 1;
  while (max_group < session.skeleton().num_groups() &&
         MedianPredictionSd(session, group_of_marker, max_group + 1) <= kNarrowPredictionPx)
    ++max_group;
  return max_group;
}

std::vector<int> GroupOfMarker(const kinematics::Skeleton& skeleton) {
  std::vector<int> group(skeleton.markers().size(), skeleton.num_groups());
  for (int g = skeleton.num_groups(); g >= 1; --g)
    for (int m : skeleton.GroupMarkers(g)) group[static_cast<size_t>(m)] = g;
  return group;
}

// One round: search, check across views, and correct the filter with the confident proposals; false when it
// labelled nothing.
bool RunRound(LabellingSession& session, const std::vector<cv::Mat>& images, const AutoLabelOptions& options,
              const Round& round, const std::vector<int>& group_of_marker,
              std::vector<std::optional<ProposalGate>>& searched, std::vector<std::vector<SeenBlob>>& seen_blobs,
              std::vector<std::optional<Proposal>>& last) {
  std::vector<Proposal> found =
      SearchAllCameras(session, images, options, round, group_of_marker, searched, seen_blobs);
  CheckRound(session, found, options);
  DoubtWhileSettling(session, found, options);
  std::vector<FrameLabel> labels;
  for (const Proposal& p : found) {
    last[static_cast<size_t>(p.marker.value) * images.size() + static_cast<size_t>(p.camera.value)] = p;
    if (p.status == ProposalStatus::kLabelled) labels.push_back({p.marker, p.camera, p.px, LabelProvenance::kAuto});
  }
  session.PutFrameLabels(labels);
  return !labels.empty();
}

// A dropped proposal whose gate has no blob of its own.
bool NoOwnBlob(const Proposal& p) {
  return p.status == ProposalStatus::kDropped &&
         (p.reason == ProposalReason::kNoBlob || p.reason == ProposalReason::kBlobRejected ||
          p.reason == ProposalReason::kBlobTaken);
}

// The grey level of the pixel nearest px, or nullopt outside the image.
std::optional<double> GreyAt(const cv::Mat& bgr, const Eigen::Vector2d& px) {
  const auto x = static_cast<int>(std::lround(px.x())), y = static_cast<int>(std::lround(px.y()));
  if (bgr.type() != CV_8UC3 || x < 0 || y < 0 || x >= bgr.cols || y >= bgr.rows) return std::nullopt;
  return video::GreyLevel(bgr.at<cv::Vec3b>(y, x));
}

// A hidden verdict on a pixel as bright as the camera's dots. In a crowd of dots (the feet, tail and rump of a
// distant bat) a visible marker merges into its neighbours' blob, whose centroid lies outside its gate; on the
// realistic rendering the 16 visible markers proposed hidden on seeds 1-3 all lay on pixels of 243 grey levels or
// more, against 289 of the 1485 right verdicts at this threshold ("Hidden verdicts on paint", docs/labelling.md).
bool OnPaint(const cv::Mat& bgr, const Proposal& p, const std::vector<SeenBlob>& seen) {
  const std::optional<double> paint = PaintGrey(seen), grey = GreyAt(bgr, p.predicted_px);
  return paint && grey && *grey >= *paint;
}

// The markers the wing hides and whose gates hold no blob of their own: proposed hidden, in one PutFrameLabels.
void ProposeHidden(LabellingSession& session, const std::vector<cv::Mat>& images,
                   const std::vector<std::vector<SeenBlob>>& seen_blobs, std::vector<std::optional<Proposal>>& last,
                   const AutoLabelOptions& options) {
  if (!options.wings_hide_markers || !session.guidance_estimate()) return;
  // At the filter's mean first (one camera's answer for all its markers), then its sigma points where that says so.
  const Eigen::Matrix3Xd markers = kinematics::MarkerPositions(session.skeleton(), session.guidance_estimate()->mean);
  std::vector<std::optional<std::vector<bool>>> behind(session.cameras().size());
  std::vector<Proposal*> candidates;
  std::vector<std::pair<MarkerIndex, CameraIndex>> slots;
  for (std::optional<Proposal>& p : last) {
    if (!p || !NoOwnBlob(*p) || session.provenance(p->marker, p->camera)) continue;
    std::optional<std::vector<bool>>& in_camera = behind[static_cast<size_t>(p->camera.value)];
    if (!in_camera)
      in_camera = BehindWing(session.skeleton(), session.cameras()[static_cast<size_t>(p->camera.value)], markers);
    if (!(*in_camera)[static_cast<size_t>(p->marker.value)]) continue;
    candidates.push_back(&*p);
    slots.emplace_back(p->marker, p->camera);
  }
  if (candidates.empty()) return;
  const filter::SigmaPoints sigma_points =
      filter::GuidanceSigmaPoints(session.skeleton(), *session.guidance_estimate(), session.estimator_options().sigma,
                                  session.guidance_joint_limits());
  const std::vector<double> share = ShareBehindWing(session.skeleton(), session.cameras(), sigma_points, slots);
  std::vector<FrameLabel> hidden;
  for (size_t i = 0; i < candidates.size(); ++i) {
    if (share[i] < options.min_hidden_share) continue;
    candidates[i]->reason = ProposalReason::kBehindWing;
    candidates[i]->confidence = share[i];
    if (share[i] < options.min_sure_hidden_share) {
      candidates[i]->status = ProposalStatus::kDoubtful;
      continue;
    }
    const auto k = static_cast<size_t>(candidates[i]->camera.value);
    if (OnPaint(images[k], *candidates[i], seen_blobs[k])) {
      candidates[i]->status = ProposalStatus::kDoubtful;
      candidates[i]->reason = ProposalReason::kHiddenOnPaint;
      continue;
    }
    candidates[i]->status = ProposalStatus::kHidden;
    hidden.push_back({candidates[i]->marker, candidates[i]->camera,
                      Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()),
                      LabelProvenance::kUntrackable});
  }
  session.PutFrameLabels(hidden);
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
      {"min_hidden_share", min_hidden_share >= 0 && min_hidden_share <= 1, "must be in [0, 1]", min_hidden_share},
      {"min_sure_hidden_share", min_sure_hidden_share >= min_hidden_share && min_sure_hidden_share <= 1,
       "must be in [min_hidden_share, 1]", min_sure_hidden_share},
      {"max_confident_mahalanobis", max_confident_mahalanobis > 0 && std::isfinite(max_confident_mahalanobis),
       "must be positive", max_confident_mahalanobis},
      {"final_rounds", final_rounds >= 0, "must be at least 0", final_rounds},
      {"threads", threads >= 0, "must be at least 0", threads},
      {"settle_frames", settle_frames >= 0, "must be at least 0", settle_frames},
  });
  if (!own) return own;
  return util::CheckMember("blobs", blobs.Check());
}

const char* ProposalStatusName(ProposalStatus status) {
  switch (status) {
    case ProposalStatus::kLabelled: return "labelled";
    case ProposalStatus::kDoubtful: return "doubtful";
    case ProposalStatus::kDropped: return "dropped";
    case ProposalStatus::kHidden: return "hidden";
  }
  return "?";
}

const char* ProposalReasonText(ProposalReason reason) {
  switch (reason) {
    case ProposalReason::kClearBlob: return "one clear blob";
    case ProposalReason::kSharedBlob: return "another marker's gate holds the same blob";
    case ProposalReason::kCrowdedGate: return "another blob in the gate is nearly as likely";
    case ProposalReason::kFarInGate: return "the blob lies far out in the gate, not where the marker is expected";
    case ProposalReason::kFaintBlob: return "the blob is much fainter than this camera's markers";
    case ProposalReason::kMergedBlob: return "the blob is two dots merged: its centre belongs to neither";
    case ProposalReason::kCrossViewOutlier: return "the other cameras see the marker elsewhere";
    case ProposalReason::kFilterSettling: return "the filter has only just started: check its first proposals";
    case ProposalReason::kNoBlob: return "no blob in the gate";
    case ProposalReason::kBlobRejected: return "the blobs in the gate failed the blob checks";
    case ProposalReason::kBlobTaken: return "the blobs in the gate went to other markers";
    case ProposalReason::kBehindWing: return "the other wing hides it from this camera";
    case ProposalReason::kHiddenOnPaint:
      return "the other wing should hide it, but its pixel is as bright as a marker: merged with a neighbour's dot?";
  }
  return "?";
}

bool ProposesHidden(const Proposal& p) {
  return p.status == ProposalStatus::kHidden ||
         (p.status == ProposalStatus::kDoubtful &&
          (p.reason == ProposalReason::kBehindWing || p.reason == ProposalReason::kHiddenOnPaint));
}

Eigen::Vector2d ShownAt(const Proposal& p) { return ProposesHidden(p) ? p.predicted_px : p.px; }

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
  const auto slots = static_cast<size_t>(session.labels().num_points() * cameras);
  std::vector<std::optional<Proposal>> last(slots);
  std::vector<std::optional<ProposalGate>> searched(slots);
  std::vector<std::vector<SeenBlob>> seen_blobs(images.size());
  const std::vector<int> group_of_marker = GroupOfMarker(session.skeleton());
  const int groups = session.skeleton().num_groups();
  AutoLabelResult result;
  const double guidance_ms_before = session.guidance_ms();
  bool labelled = false;
  for (int max_group = 0; max_group < groups;) {
    max_group = NextMaxGroup(session, group_of_marker, max_group);
    labelled =
        RunRound(session, images, options, {++result.rounds, max_group}, group_of_marker, searched, seen_blobs, last);
  }
  for (int extra = 0; labelled && extra < options.final_rounds; ++extra)
    labelled =
        RunRound(session, images, options, {++result.rounds, groups}, group_of_marker, searched, seen_blobs, last);
  ProposeHidden(session, images, seen_blobs, last, options);
  for (const std::optional<Proposal>& p : last) {
    if (!p) continue;
    result.guided = true;
    result.proposals.push_back(*p);
    result.labelled += p->status == ProposalStatus::kLabelled;
    result.doubtful += p->status == ProposalStatus::kDoubtful;
    result.dropped += p->status == ProposalStatus::kDropped;
    result.hidden += p->status == ProposalStatus::kHidden;
  }
  result.correction_ms = session.guidance_ms() - guidance_ms_before;
  result.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace chiro::labelling

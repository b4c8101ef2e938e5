#include "core/labelling/simulated_annotator.h"

#include <cmath>
#include <limits>
#include <random>

#include "core/labelling/next_best_click.h"
#include "core/util/check.h"
#include "core/util/field_check.h"

namespace chiro::labelling {
namespace {

constexpr double kMissing = std::numeric_limits<double>::infinity();

class Annotator {
 public:
  Annotator(LabellingSession& session, const kinematics::Skeleton& skeleton, const camera::PointTracks2d& truth,
            const AnnotatorOptions& options)
      : session_(session),
        skeleton_(skeleton),
        truth_(truth),
        options_(options),
        rng_(options.seed),
        noise_(0, options.click_noise_px) {
    if (options.online_prior) online_prior_.emplace(*options.online_prior, session_.rotation_prior());
    marker_group_.assign(static_cast<size_t>(truth.num_points()), 0);
    for (int g = 1; g <= skeleton.num_groups(); ++g)
      for (int m : skeleton.GroupMarkers(g)) marker_group_[static_cast<size_t>(m)] = g;
    result_.clicks_per_group.assign(static_cast<size_t>(skeleton.num_groups()), 0);
    result_.first_look_error_px.resize(static_cast<size_t>(skeleton.num_groups()));
    result_.first_look_nees.resize(static_cast<size_t>(skeleton.num_groups()));
    result_.first_look_frame.resize(static_cast<size_t>(skeleton.num_groups()));
    result_.first_look_markers.assign(static_cast<size_t>(skeleton.num_groups()), 0);
    result_.first_look_markers_right.assign(static_cast<size_t>(skeleton.num_groups()), 0);
  }

  void LabelFrame(int frame) {
    frame_ = frame;
    effort_ = FrameEffort{};
    const double guidance_before = session_.guidance_ms();
    session_.BeginFrame(frame);
    switch (session_.guidance()) {
      case Guidance::kNone: ClickEveryVisible(); break;
      case Guidance::kReproject: ReprojectLoop(); break;
      case Guidance::kFilter:
        if (!session_.filter_running()) ReprojectLoop();
        else if (options_.frames) AutoLabelLoop();
        else FilterLoop();
        break;
    }
    session_.EndFrame();
    effort_.guidance_ms = session_.guidance_ms() - guidance_before;
    result_.frames.push_back(effort_);
    if (online_prior_) online_prior_->RefitIfDue(session_, skeleton_);
  }

  AnnotationResult Finish() {
    ScoreLabels();
    if (online_prior_) {
      result_.prior_fits = online_prior_->fits();
      result_.given_prior_dropped = online_prior_->given_dropped();
    }
    return result_;
  }
  AnnotationResult& result() { return result_; }

 private:
  // The annotator loops over int indices; the session's typed ones are made here.
  Eigen::Vector2d Truth(int m, int k) const {
    return truth_.Get(camera::FrameIndex(frame_), MarkerIndex(m), CameraIndex(k));
  }
  bool Visible(int m, int k) const { return Truth(m, k).allFinite(); }
  const Prediction& PredictionOf(int m, int k) const { return session_.prediction(MarkerIndex(m), CameraIndex(k)); }
  std::optional<LabelProvenance> Provenance(int m, int k) const {
    return session_.provenance(MarkerIndex(m), CameraIndex(k));
  }
  bool Labelled(int m, int k) const { return Provenance(m, k).has_value(); }

  void ClickTruth(int m, int k) {
    const Eigen::Vector2d px = Truth(m, k) + Eigen::Vector2d(noise_(rng_), noise_(rng_));
    effort_.flagged += OutsideGate(PredictionOf(m, k), px, options_.policy);
    session_.Click(MarkerIndex(m), CameraIndex(k), px);
    ++effort_.clicks;
    ++result_.clicks_per_group[static_cast<size_t>(marker_group_[static_cast<size_t>(m)] - 1)];
  }

  void MarkAbsent(int m, int k) {
    session_.MarkAbsent(MarkerIndex(m), CameraIndex(k));
    ++effort_.absent_marks;
    ++result_.clicks_per_group[static_cast<size_t>(marker_group_[static_cast<size_t>(m)] - 1)];
  }

  // How wrong the shown state of an unlabelled (m, k) is: 0 when right,
  // the pixel error when off by more than the tolerance, infinity when the
  // prediction is missing or shown where nothing is visible.
  double Wrongness(int m, int k) const {
    const Prediction& p = PredictionOf(m, k);
    if (!Visible(m, k)) return p.shown ? kMissing : 0;
    if (!p.shown) return kMissing;
    const double error = (p.mean_px - Truth(m, k)).norm();
    return error > options_.tolerance_px ? error : 0;
  }

  void Correct(int m, int k) {
    if (Visible(m, k)) ClickTruth(m, k);
    else MarkAbsent(m, k);
  }

  void ClickEveryVisible() {
    for (int m = 0; m < truth_.num_points(); ++m)
      for (int k = 0; k < truth_.num_cameras; ++k)
        if (Visible(m, k)) ClickTruth(m, k);
  }

  // The two visible cameras whose rays to the marker are closest to perpendicular.
  std::pair<int, int> BestPair(int m, const std::vector<int>& visible) const {
    const auto& cameras = session_.cameras();
    std::pair<int, int> best{visible[0], visible[1]};
    double best_cos = 2;
    for (size_t i = 0; i < visible.size(); ++i) {
      const Eigen::Vector3d a =
          cameras[static_cast<size_t>(visible[i])].BackProject(Truth(m, visible[i])).direction_in_world;
      for (size_t j = i + 1; j < visible.size(); ++j) {
        const Eigen::Vector3d b =
            cameras[static_cast<size_t>(visible[j])].BackProject(Truth(m, visible[j])).direction_in_world;
        const double c = std::abs(a.dot(b));
        if (c < best_cos) {
          best_cos = c;
          best = {visible[i], visible[j]};
        }
      }
    }
    return best;
  }

  void ReprojectLoop() {
    for (int m = 0; m < truth_.num_points(); ++m) {
      std::vector<int> visible;
      for (int k = 0; k < truth_.num_cameras; ++k)
        if (Visible(m, k) && !Labelled(m, k)) visible.push_back(k);
      if (visible.empty()) continue;
      if (visible.size() == 1) {
        ClickTruth(m, visible[0]);
        continue;
      }
      const auto [a, b] = BestPair(m, visible);
      ClickTruth(m, a);
      ClickTruth(m, b);
      while (CorrectWorst(m, m + 1)) {
      }
      for (int k = 0; k < truth_.num_cameras; ++k)
        if (Acceptable(PredictionOf(m, k), Provenance(m, k))) session_.Accept(MarkerIndex(m), CameraIndex(k));
    }
  }

  // Corrects the worst wrong prediction among markers [first, last); false when none is wrong.
  bool CorrectWorst(int first, int last) {
    double worst = 0;
    int worst_m = -1, worst_k = -1;
    for (int m = first; m < last; ++m) {
      for (int k = 0; k < truth_.num_cameras; ++k) {
        if (Labelled(m, k)) continue;
        const double w = Wrongness(m, k);
        if (w > worst) {
          worst = w;
          worst_m = m;
          worst_k = k;
        }
      }
    }
    if (worst_m < 0) return false;
    Correct(worst_m, worst_k);
    return true;
  }

  void RecordFirstLook() {
    for (int m = 0; m < truth_.num_points(); ++m) {
      const size_t g = static_cast<size_t>(marker_group_[static_cast<size_t>(m)] - 1);
      bool right = true;
      for (int k = 0; k < truth_.num_cameras; ++k) right = right && Wrongness(m, k) == 0;
      ++result_.first_look_markers[g];
      result_.first_look_markers_right[g] += right;
      for (int k = 0; k < truth_.num_cameras; ++k) {
        const Prediction& p = PredictionOf(m, k);
        if (!p.shown || !Visible(m, k)) continue;
        const Eigen::Vector2d e = p.mean_px - Truth(m, k);
        result_.first_look_error_px[g].push_back(e.norm());
        result_.first_look_nees[g].push_back(e.dot(p.cov_px2.ldlt().solve(e)));
        result_.first_look_frame[g].push_back(frame_);
      }
    }
  }

  // The next-best click while some shown prediction is wrong: the suggestion cannot reach a marker with no
  // prediction, which worst-first corrects after.
  bool CorrectSuggested() {
    bool shown_wrong = false;
    for (int m = 0; m < truth_.num_points() && !shown_wrong; ++m)
      for (int k = 0; k < truth_.num_cameras && !shown_wrong; ++k)
        shown_wrong = !Labelled(m, k) && PredictionOf(m, k).shown && Wrongness(m, k) > 0;
    if (!shown_wrong) return false;
    for (const ClickSuggestion& s : RankClicks(session_)) {
      if (options_.click_order == ClickOrder::kNextBestWrong && Wrongness(s.marker.value, s.camera.value) == 0)
        continue;
      Correct(s.marker.value, s.camera.value);
      return true;
    }
    return false;
  }

  void FilterLoop() {
    RecordFirstLook();
    if (options_.click_order != ClickOrder::kWorstFirst) {
      while (CorrectSuggested()) {
      }
    }
    while (CorrectWorst(0, truth_.num_points())) {
    }
    if (session_.AcceptAllPredictions() > 0) ++effort_.accept_all;
  }

  // Every proposal looked at: the wrong ones fixed; the doubtful right ones accepted with the rest (the final
  // action). Returns how many of those.
  int InspectProposals(const AutoLabelResult& proposed) {
    AutoLabelTally& tally = result_.auto_labels;
    std::vector<FrameLabel> right_doubtful;
    for (const Proposal& p : proposed.proposals) {
      if (p.status == ProposalStatus::kDropped) continue;
      const int m = p.marker.value, k = p.camera.value;
      if (p.status == ProposalStatus::kHidden) {
        ++tally.proposals;
        ++tally.hidden;
        tally.wrong += Visible(m, k);
        tally.wrong_unflagged += Visible(m, k);  // a label lost unseen
        tally.wrong_hidden += Visible(m, k);
        if (Visible(m, k)) Correct(m, k);
        continue;
      }
      const bool hidden = ProposesHidden(p);  // doubtful here: kHidden was handled above
      const bool wrong = hidden ? Visible(m, k) : !Visible(m, k) || (p.px - Truth(m, k)).norm() > options_.tolerance_px;
      ++tally.proposals;
      tally.doubtful += p.status == ProposalStatus::kDoubtful;
      tally.wrong += wrong;
      tally.wrong_unflagged += wrong && p.status == ProposalStatus::kLabelled;
      if (wrong) Correct(m, k);
      else if (p.status == ProposalStatus::kDoubtful)
        right_doubtful.push_back(
            {p.marker, p.camera, p.px, hidden ? LabelProvenance::kUntrackable : LabelProvenance::kAuto});
    }
    session_.PutFrameLabels(right_doubtful);
    return static_cast<int>(right_doubtful.size());
  }

  void AutoLabelLoop() {
    RecordFirstLook();
    const AutoLabelResult proposed = AutoLabelFrame(session_, options_.frames(frame_), options_.auto_label);
    result_.auto_labels.ms.push_back(proposed.ms);
    const int accepted_doubtful = InspectProposals(proposed);
    while (CorrectWorst(0, truth_.num_points())) {
    }
    if (session_.AcceptAllPredictions() + accepted_doubtful > 0) ++effort_.accept_all;
  }

  void ScoreLabels() {
    const camera::PointTracks2d& labels = session_.labels();
    double sum = 0;
    int beyond = 0;
    for (int f = 0; f < static_cast<int>(result_.frames.size()); ++f) {
      for (int m = 0; m < truth_.num_points(); ++m) {
        for (int k = 0; k < truth_.num_cameras; ++k) {
          const camera::LabelKey key{camera::FrameIndex(f), MarkerIndex(m), CameraIndex(k)};
          const Eigen::Vector2d t = truth_.Get(key), l = labels.Get(key);
          if (!t.allFinite()) {
            result_.spurious += l.allFinite();
            continue;
          }
          if (!l.allFinite()) {
            ++result_.missed;
            continue;
          }
          const double e = (l - t).norm();
          sum += e * e;
          beyond += e > options_.tolerance_px;
          ++result_.labels;
        }
      }
    }
    result_.label_rmse_px = result_.labels ? std::sqrt(sum / result_.labels) : 0;
    result_.share_beyond_tolerance = result_.labels ? static_cast<double>(beyond) / result_.labels : 0;
  }

  LabellingSession& session_;
  const kinematics::Skeleton& skeleton_;
  const camera::PointTracks2d& truth_;
  AnnotatorOptions options_;
  std::mt19937 rng_;
  std::normal_distribution<double> noise_;
  std::vector<int> marker_group_;
  AnnotationResult result_;
  FrameEffort effort_;
  int frame_ = 0;
  std::optional<OnlinePrior> online_prior_;
};

}  // namespace

std::optional<ClickOrder> ParseClickOrder(const std::string& text) {
  if (text == "worst") return ClickOrder::kWorstFirst;
  if (text == "next-best") return ClickOrder::kNextBest;
  if (text == "next-best-wrong") return ClickOrder::kNextBestWrong;
  return std::nullopt;
}

const char* ClickOrderName(ClickOrder order) {
  switch (order) {
    case ClickOrder::kWorstFirst: return "worst";
    case ClickOrder::kNextBest: return "next-best";
    case ClickOrder::kNextBestWrong: return "next-best-wrong";
  }
  return "?";
}

util::Status AnnotatorOptions::Check() const {
  if (auto fields = util::CheckFields({
          {"tolerance_px", tolerance_px > 0 && std::isfinite(tolerance_px), "must be finite and positive",
           tolerance_px},
          {"click_noise_px", click_noise_px >= 0 && std::isfinite(click_noise_px), "must be finite and not negative",
           click_noise_px},
      });
      !fields)
    return fields;
  if (auto checked = util::CheckMember("policy", policy.Check()); !checked) return checked;
  if (auto checked = util::CheckMember("auto_label", auto_label.Check()); !checked) return checked;
  return online_prior ? util::CheckMember("online_prior", online_prior->Check()) : util::Status(util::Ok{});
}

AnnotationResult SimulateAnnotator(LabellingSession& session, const kinematics::Skeleton& skeleton,
                                   const camera::PointTracks2d& truth, const AnnotatorOptions& options,
                                   const util::ProgressCallback& progress, const util::CancelToken* cancel) {
  CHIRO_CHECK(truth.num_frames() == session.labels().num_frames() &&
                  truth.num_points() == session.labels().num_points() &&
                  truth.num_cameras == session.labels().num_cameras,
              "the truth must have the session's frames, markers and cameras");
  CHIRO_CHECK_OPTIONS(options);
  Annotator annotator(session, skeleton, truth, options);
  for (int f = 0; f < truth.num_frames(); ++f) {
    if (cancel && cancel->cancelled()) {
      annotator.result().cancelled = true;
      break;
    }
    annotator.LabelFrame(f);
    if (progress) progress(static_cast<double>(f + 1) / truth.num_frames(), "labelled frame " + std::to_string(f + 1));
  }
  return annotator.Finish();
}

}  // namespace chiro::labelling

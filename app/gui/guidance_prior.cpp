#include "app/gui/guidance_prior.h"

#include <algorithm>
#include <memory>
#include <utility>

#include "core/filter/gpdm_prior.h"

namespace chiro::gui {

GuidancePrior::GuidancePrior(const kinematics::Skeleton& skeleton, labelling::LabellingSession& session, double fps,
                             QObject* parent)
    : QObject(parent), skeleton_(skeleton), session_(session), fps_(fps) {}

labelling::OnlinePriorOptions GuidancePrior::Learning(filter::RotationModel model) const {
  labelling::OnlinePriorOptions options;
  options.model = model;
  options.fps = fps_;
  return options;
}

void GuidancePrior::SetMode(Mode mode) {
  job_.Abandon();
  mode_ = mode;
  online_.reset();
  given_.clear();
  if (mode == Mode::kPeriodic || mode == Mode::kGpdm)
    online_.emplace(
        Learning(mode == Mode::kPeriodic ? filter::RotationModel::kPeriodic : filter::RotationModel::kGpdm));
  Install(nullptr);
  FrameFinished();  // the frames labelled already may be enough
}

util::Status GuidancePrior::UseGpdm(gpdm::Model model, const QString& source) {
  auto prior = filter::GpdmPrior::Create(skeleton_, std::move(model));
  if (!prior) return prior.error();
  job_.Abandon();
  mode_ = Mode::kGivenGpdm;
  online_.reset();
  given_ = QString::fromStdString((*prior)->Describe()) + tr(" (%1)").arg(source);
  online_.emplace(Learning(filter::RotationModel::kGpdm), *prior);  // checks it, and learns one once it fails
  Install(*prior);
  FrameFinished();  // the frames labelled already may tell
  return util::Ok{};
}

void GuidancePrior::Install(std::shared_ptr<const filter::RotationPrior> prior) {
  session_.SetRotationPrior(std::move(prior));
  emit changed();
}

void GuidancePrior::FrameFinished() {
  if (!online_ || job_.running()) return;
  labelling::FilteredPoses poses = session_.PosesSoFar();
  if (online_->given()) {
    if (online_->KeepGiven(poses)) return;
    Install(nullptr);  // constant velocity until a learned prior
  }
  if (!online_->Due(static_cast<int>(poses.frames.size()))) return;
  // The worker reads only its copies (and the skeleton, which outlives the document's jobs).
  BackgroundJob::Work work = [this, options = online_->options(), process = session_.estimator_options().process,
                              poses = std::move(poses)](const util::ProgressCallback& progress,
                                                        const util::CancelToken& cancel) {
    auto fitted = std::make_shared<labelling::FittedOnlinePrior>(
        labelling::FitOnlinePrior(skeleton_, options, process, poses, progress, &cancel));
    return std::function<void()>([this, fitted] {
      if (!online_) return;
      online_->Record(fitted->fit);
      if (fitted->prior) Install(fitted->prior);
      else emit changed();
    });
  };
  job_.Start(std::move(work), [](double, const std::string&) {});
  emit changed();
}

QString GuidancePrior::status() const {
  if (mode_ == Mode::kConstantVelocity) return tr("constant velocity");
  if (mode_ == Mode::kGivenGpdm) {
    if (!online_ || online_->given()) return given_;
    return LearnedStatus(tr("GPDM")) + tr("; the given %1 was dropped: %2")
                                           .arg(given_, QString::fromStdString(online_->given_dropped()->description));
  }
  return LearnedStatus(mode_ == Mode::kPeriodic ? tr("periodic") : tr("GPDM"));
}

QString GuidancePrior::LearnedStatus(const QString& kind) const {
  const std::string last = online_->Status();
  QString text;
  if (const labelling::OnlinePriorFit* installed = online_->last_installed(); session_.rotation_prior() && installed) {
    const auto fits = std::count_if(online_->fits().begin(), online_->fits().end(),
                                    [](const labelling::OnlinePriorFit& fit) { return fit.first_frame >= 0; });
    text = QString::fromStdString(session_.rotation_prior()->Describe()) +
           tr(", learned while labelling (fit %1, to the frames up to %2)").arg(fits).arg(installed->first_frame - 1);
  } else if (last.empty())
    text = tr("constant velocity until %1 frames are labelled (%2 so far), then a %3 prior")
               .arg(online_->options().FirstFitFrames())
               .arg(session_.PosesSoFar().frames.size())
               .arg(kind);
  else text = tr("constant velocity; the %1 prior was %2").arg(kind, QString::fromStdString(last));
  return fitting() ? text + tr("; fitting a %1 prior to the frames labelled so far…").arg(kind) : text;
}

}  // namespace chiro::gui

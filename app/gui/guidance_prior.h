// The labelling guidance's flapping prior in the workbench (core/labelling/online_prior.h). Learned: once
// enough frames are labelled, a periodic prior or a GPDM is fitted on a worker thread to the guidance filter's
// poses so far, and refitted as labelling goes on; each fit switches the guidance filter over from the next
// prediction on. Given: a GPDM trained on another trial (a model file, or the project's) predicts from the
// start, and is checked on the labelled frames as a learned fit is validated; once it fails, constant velocity
// guides and a GPDM is learned as in kGpdm. The estimator dock shows status() and offers the choice.
#pragma once

#include <QObject>
#include <QString>
#include <optional>

#include "app/gui/background_job.h"
#include "core/gpdm/model.h"
#include "core/kinematics/skeleton.h"
#include "core/labelling/labelling_session.h"
#include "core/labelling/online_prior.h"

namespace chiro::gui {

class GuidancePrior : public QObject {
  Q_OBJECT

 public:
  enum class Mode { kConstantVelocity, kPeriodic, kGpdm, kGivenGpdm };

  GuidancePrior(const kinematics::Skeleton& skeleton, labelling::LabellingSession& session, double fps,
                QObject* parent = nullptr);

  // kConstantVelocity, kPeriodic or kGpdm (learned from the next finished frame on); drops the prior in use.
  void SetMode(Mode mode);
  // kGivenGpdm: the model predicts from now on (until it fails its check); refused when it cannot be the
  // skeleton's prior.
  util::Status UseGpdm(gpdm::Model model, const QString& source);
  // After each finished frame: starts a fit when one is due and none runs.
  void FrameFinished();

  Mode mode() const { return mode_; }
  bool fitting() const { return job_.running(); }
  const labelling::OnlinePrior* online() const { return online_ ? &*online_ : nullptr; }
  QString status() const;  // which prior guides, or what it waits for

 signals:
  void changed();  // status() changed: a fit started, finished or was refused, or the mode changed

 private:
  void Install(std::shared_ptr<const filter::RotationPrior> prior);
  labelling::OnlinePriorOptions Learning(filter::RotationModel model) const;
  QString LearnedStatus(const QString& kind) const;  // with online_: the prior learned, or what it waits for

  const kinematics::Skeleton& skeleton_;
  labelling::LabellingSession& session_;
  double fps_;
  Mode mode_ = Mode::kConstantVelocity;
  std::optional<labelling::OnlinePrior> online_;
  QString given_;  // the given GPDM's description and source
  BackgroundJob job_;
};

}  // namespace chiro::gui

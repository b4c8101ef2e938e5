// The guidance filter's flapping prior, learned while labelling (docs/labelling.md, "The flapping prior while
// labelling"). Once enough frames are labelled, the prior is fitted to the filter's poses so far
// (LabellingSession::PosesSoFar) and refitted as labelling goes on; each fit replaces the one before from the
// next prediction on (LabellingSession::SetRotationPrior). The workbench fits on a worker thread
// (FitOnlinePrior reads only its arguments); the simulated annotator fits in line (RefitNow), so its figures
// include the frames before the first prior.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/filter/process_model.h"
#include "core/filter/rotation_prior.h"
#include "core/gpdm/trainer.h"
#include "core/kinematics/skeleton.h"
#include "core/labelling/labelling_session.h"
#include "core/util/expected.h"
#include "core/util/progress.h"

namespace chiro::labelling {

struct OnlinePriorOptions {
  filter::RotationModel model = filter::RotationModel::kPeriodic;  // kPeriodic or kGpdm
  double fps = 120;  // the periodic prior's time base, and the first fit's
  // Flight to fit the first prior to: two wingbeats at 8 Hz (30 frames at 120 fps, 15 at 60). At 60 fps a first
  // fit at 38 frames guided only the last third of a 1 s flight (docs/labelling.md, "The first fit in seconds").
  double first_fit_seconds = 0.25;
  // Labelled frames before the first fit; unset: first_fit_seconds of frames (rounded up) and validation_frames.
  std::optional<int> first_fit_frames{};
  int refit_every_frames = 10;  // labelled frames more before the next (10 against 30: 6-7 actions a frame against 7-9)
  // A fit sees at most the latest this many labelled frames: a GPDM's training grows with the cube of its
  // frames (120 frames: 2 s on this machine), and the periodic prior fits a window of its own.
  int max_fit_frames = 150;
  // A fit is tried first without its latest validation_frames, and must predict them, a frame ahead from the
  // filter's poses, with an RMS error at most max_validation_error_ratio times constant velocity's; otherwise it
  // is refused. A GPDM fitted to the first 30 frames of the demo's Track forward predicted its own frames 3 times
  // better than constant velocity and the next 8 frames 4.6 times worse, and lost the wing; one that predicted
  // them 1.2 times worse still helped the annotator (docs/labelling.md, "A learned prior that extrapolates
  // badly"). validation_frames 0: no check.
  int validation_frames = 8;
  double max_validation_error_ratio = 2;
  // A given prior must predict the latest validation_frames no worse than constant velocity, which guides
  // without it: a learned fit may be worse at first and improve with its refits, a file does not. A GPDM of another
  // flight predicted 1.1-1.3 times worse at 60 fps and 2.0-2.5 times at 120 fps, and cost 18-38 actions a frame
  // against 6-10 without it; one of the same flight 0.02-0.1 times (docs/labelling.md, "A GPDM from another
  // flight").
  double max_given_error_ratio = 1;
  // And its gates come from the variance it claims: at 60 fps the other flight's errors were 9-13 times that
  // variance; the priors learned online that helped 0.06-2.9, the same flight's 0.06-0.8.
  double max_given_normalised_error = 4;
  gpdm::TrainOptions training{};

  int FirstFitFrames() const;
  // The fewest frames a GPDM is fitted to: first_fit_seconds of them.
  int MinGpdmFrames() const;

  // model periodic or gpdm, fps finite and positive, first_fit_seconds positive, FirstFitFrames() >= 2,
  // refit_every_frames >= 1, max_fit_frames >= FirstFitFrames(), validation_frames >= 0,
  // max_validation_error_ratio, max_given_error_ratio and max_given_normalised_error > 0, training's.
  util::Status Check() const;
};

// The latest `frames` of poses (all when there are fewer), with their segments.
FilteredPoses LatestPoses(const FilteredPoses& poses, int frames);

struct OnlinePriorFit {
  int labelled_frames = 0;  // the poses it was fitted to
  int first_frame = 0;      // the first frame it predicted (-1: refused)
  std::string description;  // the prior's, or why it was refused
  double ms = 0;            // wall time of the fit
};

struct FittedOnlinePrior {
  std::shared_ptr<const filter::RotationPrior> prior;  // null: refused
  OnlinePriorFit fit;
};

// The RMS error (rad, over the prior's DOFs) of one-frame-ahead predictions of the poses' rows from `first` on,
// each from the row before: the prior's (its state followed from row 0) and constant velocity's. Only rows with
// the two frames before them in the poses count.
struct OneFrameAheadErrors {
  double prior_rms = 0, constant_velocity_rms = 0;
  double prior_normalised = 0;  // the prior's mean squared error over the variance it claims (1: honest)
  int predictions = 0;
};
OneFrameAheadErrors PredictionErrors(const filter::RotationPrior& prior, const FilteredPoses& poses, int first);

// Fitted to LatestPoses(poses, options.max_fit_frames) after its validation (validation_frames), timed.
// process: the guidance estimator's, whose ProcessSigma is the periodic prior's least process noise per DOF.
FittedOnlinePrior FitOnlinePrior(const kinematics::Skeleton& skeleton, const OnlinePriorOptions& options,
                                 const filter::ProcessNoiseOptions& process, const FilteredPoses& poses,
                                 const util::ProgressCallback& progress = {},
                                 const util::CancelToken* cancel = nullptr);

// A prior given from the start (a GPDM trained on another trial) checked on the labelled frames: over the latest
// validation_frames of poses, a frame ahead, its RMS error at most max_given_error_ratio times constant
// velocity's, and its mean squared error at most max_given_normalised_error times the variance it claims. Ok while
// too few frames tell, or with validation_frames 0.
util::Status CheckGivenPrior(const filter::RotationPrior& prior, const OnlinePriorOptions& options,
                             const FilteredPoses& poses);

// When to fit, and what each fit gave. A given prior guides until it fails CheckGivenPrior (checked from
// validation_frames + 2 labelled frames on, and every refit_every_frames more); then it is dropped, and priors
// are learned from the labelled frames as without one. A GPDM of another flight misled the annotator (18-38
// actions a frame, against 6-10 learning one; docs/labelling.md, "A GPDM from another flight").
class OnlinePrior {
 public:
  explicit OnlinePrior(OnlinePriorOptions options, std::shared_ptr<const filter::RotationPrior> given = nullptr);

  const OnlinePriorOptions& options() const { return options_; }
  bool Due(int labelled_frames) const;
  // Records a fit (or a refusal, first_frame -1): the next one is due refit_every_frames later either way.
  void Record(OnlinePriorFit fit);
  const std::vector<OnlinePriorFit>& fits() const { return fits_; }
  const OnlinePriorFit* last_installed() const;  // null: none yet
  // The last prior installed, or the last refusal when none was (empty: no fit yet).
  std::string Status() const;

  const std::shared_ptr<const filter::RotationPrior>& given() const { return given_; }  // null: none, or dropped
  // When the given prior was dropped: the labelled frames then, and why (first_frame -1).
  const std::optional<OnlinePriorFit>& given_dropped() const { return given_dropped_; }
  // Checks the given prior when due; false when it failed now (and was dropped): the caller stops its guiding.
  bool KeepGiven(const FilteredPoses& poses);

  // Checks a given prior (dropped: constant velocity guides) or fits in line when due and installs the prior in
  // the session; true when a prior was installed.
  bool RefitIfDue(LabellingSession& session, const kinematics::Skeleton& skeleton);

 private:
  OnlinePriorOptions options_;
  std::vector<OnlinePriorFit> fits_;
  std::shared_ptr<const filter::RotationPrior> given_;
  int given_checked_at_ = -1;  // labelled frames at the last check
  std::optional<OnlinePriorFit> given_dropped_;
};

}  // namespace chiro::labelling

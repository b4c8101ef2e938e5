// A simulated careful annotator: labels a sequence through a LabellingSession,
// knowing the true pixels, and counts its actions.
//
// Every click lands on the truth plus Gaussian click noise. Actions: one per
// click, one per "not visible here" mark, one per "accept all shown
// predictions". The annotator never leaves a prediction further than the
// tolerance from the truth, so fewer actions never cost accuracy.
// Per guidance mode (docs/labelling.md):
//   none       click every visible marker in every camera;
//   reproject  per marker, click the two cameras whose rays meet closest to a
//              right angle, then correct the worst reprojection (click, or
//              mark absent) until all are within tolerance; the good
//              reprojections fill the other cameras without an action
//              (Label3D); a marker seen by one camera is clicked;
//   filter     while some prediction is wrong (off by more than the tolerance,
//              missing where the marker is visible, or shown where it is not),
//              correct the worst one; the filter re-corrects the frame and the
//              annotator looks again; then one action accepts every shown
//              prediction. Until the filter starts (first frame) it works as
//              reproject. With ClickOrder::kNextBest it corrects, while some
//              shown prediction is wrong, the slot that SuggestNextClick
//              (next_best_click.h) suggests instead: a click, or "not visible"
//              where the marker is not, and a click even where the prediction
//              is right, as a person who follows the suggestion does; with
//              kNextBestWrong it passes over suggestions whose prediction is
//              right (looking costs no action) and corrects the first wrong one.
// With an online prior the annotator fits it as the workbench does, in line
// after each frame when it is due (online_prior.h).
// On pixels (AnnotatorOptions::frames set), the filter mode auto-labels each
// frame first (auto_label.h) and inspects every proposal, kept or doubtful,
// against the truth: a wrong one (beyond the tolerance, or where the marker is
// not visible) is fixed with a click or an absent mark, one action each; the
// doubtful ones that are right are accepted with the rest. Then it works as
// without pixels on what is left (wrong or missing predictions), and one action
// accepts everything. The kept proposals that were wrong are the loop's
// unflagged errors: a person trusting the auto labels would have missed them.
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/point_tracks.h"
#include "core/labelling/auto_label.h"
#include "core/labelling/label_policy.h"
#include "core/labelling/labelling_session.h"
#include "core/labelling/online_prior.h"
#include "core/util/progress.h"

namespace chiro::labelling {

// Which slot the filter mode corrects next: the wrong prediction furthest from the truth, the workbench's
// suggestion (next_best_click.h), or its best-ranked suggestion whose prediction is wrong.
enum class ClickOrder { kWorstFirst, kNextBest, kNextBestWrong };
std::optional<ClickOrder> ParseClickOrder(const std::string& text);  // "worst" | "next-best" | "next-best-wrong"
const char* ClickOrderName(ClickOrder order);

struct AnnotatorOptions {
  double tolerance_px = 2;
  double click_noise_px = 0.5;  // standard deviation per coordinate
  unsigned seed = 1;
  LabelPolicy policy;  // the workbench's: which clicks it would flag
  // With a rotation prior in the session from the start (a GPDM file), that prior is checked on the labelled
  // frames and dropped for learned ones once it fails (OnlinePrior).
  std::optional<OnlinePriorOptions> online_prior{};
  ClickOrder click_order = ClickOrder::kWorstFirst;
  // One decoded image per camera of a frame: set, the filter mode auto-labels from them.
  std::function<std::vector<cv::Mat>(int frame)> frames{};
  AutoLabelOptions auto_label{};

  // A positive tolerance, click noise >= 0, the policy's, the online prior's and the auto-labelling's own.
  util::Status Check() const;
};

// What auto-labelling proposed over the sequence, judged against the truth (the tolerance).
struct AutoLabelTally {
  int proposals = 0;  // kept and doubtful, each looked at by the annotator
  int doubtful = 0;
  int wrong = 0;            // beyond the tolerance from the truth, or where the marker is not visible
  int wrong_unflagged = 0;  // of those, kept without doubt: accepted unseen by a trusting person
  int hidden = 0;           // proposed hidden (the wing hides the marker, no blob of its own); doubtful ones not
  int wrong_hidden = 0;     // of those, visible after all (counted in wrong and wrong_unflagged too)
  std::vector<double> ms;   // per auto-labelled frame
  double wrong_share() const { return proposals ? static_cast<double>(wrong) / proposals : 0; }
};

struct FrameEffort {
  int clicks = 0;
  int absent_marks = 0;
  int accept_all = 0;
  int flagged = 0;  // clicks outside their prediction's gate, as the workbench would flag them
  double guidance_ms = 0;
  int actions() const { return clicks + absent_marks + accept_all; }
};

struct AnnotationResult {
  std::vector<FrameEffort> frames;
  std::vector<int> clicks_per_group;  // [g - 1], marker clicks and absent marks
  // The filter's first look at each frame, before any click, per group [g - 1]:
  // pixel error of every shown prediction of a visible marker, and its
  // normalised squared error e' S^-1 e (chi-square with 2 degrees of freedom,
  // median 1.39, when the predicted covariance S is honest).
  std::vector<std::vector<double>> first_look_error_px, first_look_nees;
  std::vector<std::vector<int>> first_look_frame;  // the frame of each of those
  // Markers looked at first and those right in every camera: each marker with
  // a wrong camera costs at least one click, a floor for the filter mode.
  std::vector<int> first_look_markers, first_look_markers_right;
  // Final labels against the truth, over every visible marker and camera.
  double label_rmse_px = 0;
  double share_beyond_tolerance = 0;
  int labels = 0;
  int missed = 0;                          // visible but left unlabelled
  int spurious = 0;                        // labelled where the marker is not visible
  std::vector<OnlinePriorFit> prior_fits;  // with an online prior: every fit, refusals too
  std::optional<OnlinePriorFit> given_prior_dropped;  // when the given prior failed its check
  AutoLabelTally auto_labels;              // on pixels
  bool cancelled = false;
};

// truth: the true raw pixels (NaN where a marker is not visible), one row per
// frame of the session.
AnnotationResult SimulateAnnotator(LabellingSession& session, const kinematics::Skeleton& skeleton,
                                   const camera::PointTracks2d& truth, const AnnotatorOptions& options,
                                   const util::ProgressCallback& progress = {},
                                   const util::CancelToken* cancel = nullptr);

}  // namespace chiro::labelling

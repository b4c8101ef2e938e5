// The next-best click: the unlabelled (marker, camera) whose click would tell most about the clicks the other
// unlabelled slots of the frame still need (docs/labelling.md, "The next-best click").
//
// The filter's estimate of the frame, projected through every camera by its sigma points as the guidance does,
// gives the joint predicted distribution of every candidate slot's pixel y, the cross-covariances S_rs between
// slots included. A click at slot s is z_s = y_s + v_s with v_s ~ N(0, R), R the estimator's pixel noise; the
// click a remaining slot r would need is z_r likewise. The gain of clicking s is
//   sum over the other candidates r of I(z_r; z_s) = 0.5 log(det C_rr / det C_r|s),
//   C = S + R,   C_r|s = C_rr - C_rs C_ss^-1 C_sr,
// the entropy the click at s takes off each remaining slot's click. R on the remaining slots too: a slot known
// far better than a click can be made adds nothing, where its bare ellipse's ratio det S_rr / det S_r|s could be
// as large as a wide one's.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "core/labelling/labelling_session.h"

namespace chiro::labelling {

struct ClickSuggestion {
  MarkerIndex marker;
  CameraIndex camera;
  double gain_nats = 0;
};

// The candidate with the largest gain among the unlabelled slots with a shown prediction. nullopt when the
// filter does not guide this frame (guidance_estimate() is empty: reprojections have no covariance to score,
// and the workbench then suggests nothing) or no candidate is left.
std::optional<ClickSuggestion> SuggestNextClick(const LabellingSession& session);

// The gain of each of N slots. pixels: 2N x L, rows 2i and 2i + 1 slot i's pixel at each of L sigma points;
// wm, wc: the sigma points' mean and covariance weights; noise_px2: a click's variance per coordinate (> 0).
// A slot whose predicted covariance plus noise is not positive definite (negative weights can do that) gains 0
// and gives none.
Eigen::VectorXd ClickGains(const Eigen::MatrixXd& pixels, const Eigen::VectorXd& wm, const Eigen::VectorXd& wc,
                           double noise_px2);

}  // namespace chiro::labelling

#include "core/labelling/next_best_click.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "core/filter/guidance.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/util/check.h"

namespace chiro::labelling {
namespace {

// det(I - K K^T) of two slots that a click determines completely; only rounding takes it below this.
constexpr double kMinDeterminant = 1e-12;

// The slots [begin, end) of one marker.
struct MarkerRun {
  int marker = 0;
  Eigen::Index begin = 0, end = 0;
};

std::vector<MarkerRun> MarkerRuns(const CandidateSlots& candidates) {
  std::vector<MarkerRun> runs;
  for (size_t i = 0; i < candidates.keys.size(); ++i) {
    const int marker = candidates.keys[i].first.value;
    const auto index = static_cast<Eigen::Index>(i);
    if (runs.empty() || runs.back().marker != marker) runs.push_back({marker, index, index});
    ++runs.back().end;
  }
  return runs;
}

// Each slot's Jacobian times the inverse of the Cholesky factor L_i of its C_ii = J_i Sigma_mm J_i^T + R, two
// rows per slot. Two whitened slots' K_rs = L_r^-1 S_rs L_s^-T then give det C_r|s / det C_rr = det(I - K K^T).
Eigen::MatrixXd WhitenedJacobians(const CandidateSlots& candidates, double noise_px2) {
  Eigen::MatrixXd out(2 * static_cast<Eigen::Index>(candidates.keys.size()), 3);
  for (size_t i = 0; i < candidates.keys.size(); ++i) {
    const camera::Matrix23d& j = candidates.jacobians[i];
    const int m = candidates.keys[i].first.value;
    const Eigen::Matrix2d c =
        j * candidates.marker_cov.block<3, 3>(3 * m, 3 * m) * j.transpose() + noise_px2 * Eigen::Matrix2d::Identity();
    const Eigen::LLT<Eigen::Matrix2d> llt(c);
    const auto row = 2 * static_cast<Eigen::Index>(i);
    if (llt.info() == Eigen::Success) out.middleRows<2>(row) = llt.matrixL().solve(j);
    else out.middleRows<2>(row).setZero();
  }
  return out;
}

// det(I - K K^T) for the whitened cross-covariance K of two slots: I(z_r; z_s) = -0.5 log of it.
double PairDeterminant(const Eigen::Matrix2d& k) {
  const double det_k = k.determinant();
  return std::max(1 - k.squaredNorm() + det_k * det_k, kMinDeterminant);
}

// -0.5 log of a product of pairs' determinants with few logs (they were most of the time): the running
// product, flushed before it can underflow.
class Information {
 public:
  void Add(double determinant) {
    product_ *= determinant;
    if (product_ < 1e-200) Flush();
  }
  double Nats() {
    Flush();
    return nats_;
  }

 private:
  void Flush() {
    nats_ -= 0.5 * std::log(product_);
    product_ = 1;
  }
  double product_ = 1, nats_ = 0;
};

}  // namespace

std::optional<CandidateSlots> PredictCandidates(const LabellingSession& session) {
  const std::optional<filter::FrameEstimate>& estimate = session.guidance_estimate();
  if (!estimate) return std::nullopt;
  CandidateSlots out;
  const int markers = session.labels().num_points();
  for (int m = 0; m < markers; ++m) {
    for (int k = 0; k < session.labels().num_cameras; ++k) {
      const MarkerIndex marker(m);
      const CameraIndex camera(k);
      if (!session.provenance(marker, camera) && session.prediction(marker, camera).shown)
        out.keys.emplace_back(marker, camera);
    }
  }
  if (out.keys.empty()) return out;
  const filter::SigmaPoints sigma = filter::GuidanceSigmaPoints(
      session.skeleton(), *estimate, session.estimator_options().sigma, session.guidance_joint_limits());
  Eigen::MatrixXd positions(3 * markers, sigma.points.cols());
  for (Eigen::Index c = 0; c < sigma.points.cols(); ++c)
    positions.col(c) = kinematics::MarkerPositions(session.skeleton(), Eigen::VectorXd(sigma.points.col(c))).reshaped();
  const Eigen::VectorXd mean = positions * sigma.wm;
  const Eigen::MatrixXd deviations = positions.colwise() - mean;
  out.marker_cov = deviations * sigma.wc.asDiagonal() * deviations.transpose();
  for (const auto& [marker, camera] : out.keys)
    out.jacobians.push_back(
        session.cameras()[static_cast<size_t>(camera.value)].ProjectJacobian(mean.segment<3>(3 * marker.value)));
  return out;
}

Eigen::VectorXd ClickGains(const CandidateSlots& candidates, double noise_px2) {
  CHIRO_CHECK(candidates.jacobians.size() == candidates.keys.size(), "one Jacobian per slot");
  CHIRO_CHECK(noise_px2 > 0 && std::isfinite(noise_px2), "the click noise must be finite and positive");
  const Eigen::MatrixXd white = WhitenedJacobians(candidates, noise_px2);
  const std::vector<MarkerRun> runs = MarkerRuns(candidates);
  Eigen::VectorXd gains = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(candidates.keys.size()));
  // I(z_r; z_s) is symmetric: each pair once, for both slots, one pair of markers' slots at a time.
  for (size_t a = 0; a < runs.size(); ++a) {
    const MarkerRun& ra = runs[a];
    for (size_t b = a; b < runs.size(); ++b) {
      const MarkerRun& rb = runs[b];
      const Eigen::MatrixXd k = white.middleRows(2 * ra.begin, 2 * (ra.end - ra.begin)) *
                                candidates.marker_cov.block<3, 3>(3 * ra.marker, 3 * rb.marker) *
                                white.middleRows(2 * rb.begin, 2 * (rb.end - rb.begin)).transpose();
      std::vector<Information> columns(static_cast<size_t>(rb.end - rb.begin));
      for (Eigen::Index r = ra.begin; r < ra.end; ++r) {
        Information row;
        for (Eigen::Index s = a == b ? r + 1 : rb.begin; s < rb.end; ++s) {
          const double determinant = PairDeterminant(k.block<2, 2>(2 * (r - ra.begin), 2 * (s - rb.begin)));
          row.Add(determinant);
          columns[static_cast<size_t>(s - rb.begin)].Add(determinant);
        }
        gains(r) += row.Nats();
      }
      for (Eigen::Index s = rb.begin; s < rb.end; ++s) gains(s) += columns[static_cast<size_t>(s - rb.begin)].Nats();
    }
  }
  return gains;
}

std::vector<ClickSuggestion> RankClicks(const LabellingSession& session) {
  const std::optional<CandidateSlots> candidates = PredictCandidates(session);
  if (!candidates) return {};
  const double noise_px = session.estimator_options().pixel_noise_px;
  const Eigen::VectorXd gains = ClickGains(*candidates, noise_px * noise_px);
  std::vector<ClickSuggestion> ranked;
  for (size_t i = 0; i < candidates->keys.size(); ++i)
    ranked.push_back({candidates->keys[i].first, candidates->keys[i].second, gains(static_cast<Eigen::Index>(i))});
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const ClickSuggestion& a, const ClickSuggestion& b) { return a.gain_nats > b.gain_nats; });
  return ranked;
}

std::optional<ClickSuggestion> SuggestNextClick(const LabellingSession& session) {
  const std::vector<ClickSuggestion> ranked = RankClicks(session);
  return ranked.empty() ? std::nullopt : std::optional<ClickSuggestion>(ranked.front());
}

}  // namespace chiro::labelling

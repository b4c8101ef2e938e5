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

// Slots per block of the cross-covariance product: 128 columns keep a block of 21 x 34 slots' rows near 1.4 MB.
constexpr Eigen::Index kBlockSlots = 64;
// det(I - K K^T) of two slots that a click determines completely; only rounding takes it below this.
constexpr double kMinDeterminant = 1e-12;

// Each slot's rows times the inverse of the Cholesky factor L_i of its C_ii = S_ii + R. Two whitened slots'
// cross-covariance K_rs = L_r^-1 S_rs L_s^-T then gives det C_r|s / det C_rr = det(I - K_rs K_rs^T).
Eigen::MatrixXd Whiten(const Eigen::MatrixXd& deviations, const Eigen::VectorXd& wc, double noise_px2) {
  Eigen::MatrixXd out(deviations.rows(), deviations.cols());
  for (Eigen::Index i = 0; i < deviations.rows() / 2; ++i) {
    const Eigen::Matrix<double, 2, Eigen::Dynamic> d = deviations.middleRows<2>(2 * i);
    const Eigen::Matrix2d c = d * wc.asDiagonal() * d.transpose() + noise_px2 * Eigen::Matrix2d::Identity();
    const Eigen::LLT<Eigen::Matrix2d> llt(c);
    if (llt.info() == Eigen::Success) out.middleRows<2>(2 * i) = llt.matrixL().solve(d);
    else out.middleRows<2>(2 * i).setZero();
  }
  return out;
}

// I(z_r; z_s) = -0.5 log det(I - K K^T) for the whitened cross-covariance K of two slots.
double PairInformation(const Eigen::Matrix2d& k) {
  const double det_k = k.determinant();
  return -0.5 * std::log(std::max(1 - k.squaredNorm() + det_k * det_k, kMinDeterminant));
}

}  // namespace

Eigen::VectorXd ClickGains(const Eigen::MatrixXd& pixels, const Eigen::VectorXd& wm, const Eigen::VectorXd& wc,
                           double noise_px2) {
  CHIRO_CHECK(pixels.rows() % 2 == 0 && pixels.cols() == wm.size() && wm.size() == wc.size(),
              "two rows per slot and one column per sigma point");
  CHIRO_CHECK(noise_px2 > 0 && std::isfinite(noise_px2), "the click noise must be finite and positive");
  const Eigen::VectorXd mean = pixels * wm;
  const Eigen::MatrixXd white = Whiten(pixels.colwise() - mean, wc, noise_px2);
  const Eigen::MatrixXd weighted = white * wc.asDiagonal();
  const Eigen::Index n = pixels.rows() / 2;
  Eigen::VectorXd gains = Eigen::VectorXd::Zero(n);
  // I(z_r; z_s) is symmetric: each pair r > s once, for both slots, a block of s at a time.
  for (Eigen::Index first = 0; first < n; first += kBlockSlots) {
    const Eigen::Index count = std::min(kBlockSlots, n - first);
    const Eigen::MatrixXd k =
        weighted.bottomRows(2 * (n - first)) * white.middleRows(2 * first, 2 * count).transpose();
    for (Eigen::Index s = 0; s < count; ++s) {
      for (Eigen::Index r = s + 1; r < n - first; ++r) {
        const double information = PairInformation(k.block<2, 2>(2 * r, 2 * s));
        gains(first + s) += information;
        gains(first + r) += information;
      }
    }
  }
  return gains;
}

std::optional<ClickSuggestion> SuggestNextClick(const LabellingSession& session) {
  const std::optional<filter::FrameEstimate>& estimate = session.guidance_estimate();
  if (!estimate) return std::nullopt;
  std::vector<std::pair<MarkerIndex, CameraIndex>> slots;
  for (int m = 0; m < session.labels().num_points(); ++m) {
    for (int k = 0; k < session.labels().num_cameras; ++k) {
      const MarkerIndex marker(m);
      const CameraIndex camera(k);
      if (!session.provenance(marker, camera) && session.prediction(marker, camera).shown)
        slots.emplace_back(marker, camera);
    }
  }
  if (slots.empty()) return std::nullopt;
  const filter::SigmaPoints sigma = filter::GuidanceSigmaPoints(
      session.skeleton(), *estimate, session.estimator_options().sigma, session.guidance_joint_limits());
  Eigen::MatrixXd pixels(2 * static_cast<Eigen::Index>(slots.size()), sigma.points.cols());
  for (Eigen::Index c = 0; c < sigma.points.cols(); ++c) {
    const Eigen::Matrix3Xd x = kinematics::MarkerPositions(session.skeleton(), Eigen::VectorXd(sigma.points.col(c)));
    for (size_t i = 0; i < slots.size(); ++i) {
      const auto [marker, camera] = slots[i];
      pixels.block<2, 1>(2 * static_cast<Eigen::Index>(i), c) =
          session.cameras()[static_cast<size_t>(camera.value)].Project(x.col(marker.value));
    }
  }
  const double noise_px = session.estimator_options().pixel_noise_px;
  const Eigen::VectorXd gains = ClickGains(pixels, sigma.wm, sigma.wc, noise_px * noise_px);
  Eigen::Index best = 0;
  gains.maxCoeff(&best);
  return ClickSuggestion{slots[static_cast<size_t>(best)].first, slots[static_cast<size_t>(best)].second,
                         gains(best)};
}

}  // namespace chiro::labelling

#include "core/filter/sigma_points.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/util/check.h"
#include "core/util/check_op.h"
#include "core/util/field_check.h"

namespace chiro::filter {
namespace {

Eigen::MatrixXd SymmetricRoot(const Eigen::MatrixXd& P) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(0.5 * (P + P.transpose()));
  const Eigen::VectorXd roots = eigen.eigenvalues().cwiseMax(0).cwiseSqrt();
  return eigen.eigenvectors() * roots.asDiagonal() * eigen.eigenvectors().transpose();
}

bool FiniteAndNotNegative(double value) { return std::isfinite(value) && value >= 0; }

}  // namespace

util::Status SigmaPointOptions::Check() const {
  return util::CheckFields({
      {"lambda", FiniteAndNotNegative(lambda), "must be finite and not negative", lambda},
      {"alpha", alpha > 0 && alpha <= 1, "must be in (0, 1]", alpha},
      {"beta", FiniteAndNotNegative(beta), "must be finite and not negative", beta},
      {"kappa", FiniteAndNotNegative(kappa), "must be finite and not negative", kappa},
  });
}

Eigen::MatrixXd SquareRoot(const Eigen::MatrixXd& P, MatrixSquareRoot kind) {
  if (kind == MatrixSquareRoot::kSymmetric) return SymmetricRoot(P);
  const Eigen::MatrixXd symmetric = 0.5 * (P + P.transpose());
  const double scale = std::max(symmetric.diagonal().cwiseAbs().maxCoeff(), 1e-300);
  double jitter = 0;
  for (int attempt = 0; attempt < 8; ++attempt) {
    const Eigen::LLT<Eigen::MatrixXd> llt(symmetric + jitter * Eigen::MatrixXd::Identity(P.rows(), P.cols()));
    if (llt.info() == Eigen::Success) return llt.matrixL();
    jitter = jitter == 0 ? 1e-12 * scale : 10 * jitter;
  }
  return SymmetricRoot(P);
}

SigmaPoints MakeSigmaPoints(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov, const SigmaPointOptions& o,
                            const std::vector<int>& blocks) {
  const Eigen::Index n = mean.size();
  CHIRO_CHECK(cov.rows() == n && cov.cols() == n, "covariance size does not match the mean");
  const double nd = static_cast<double>(n);
  const double lambda = o.weights == SigmaWeights::kAuthors ? o.lambda : o.alpha * o.alpha * (nd + o.kappa) - nd;
  CHIRO_CHECK(nd + lambda > 0, "sigma-point spread n + lambda must be positive");
  SigmaPoints s;
  s.wm = Eigen::VectorXd::Constant(2 * n + 1, 1 / (2 * (nd + lambda)));
  s.wc = s.wm;
  s.wm(0) = lambda / (nd + lambda);
  s.wc(0) = s.wm(0) + 1 - o.alpha * o.alpha + o.beta;
  Eigen::MatrixXd root = Eigen::MatrixXd::Zero(n, n);
  if (blocks.empty()) {
    root = SquareRoot(cov, o.square_root);
  } else {
    Eigen::Index start = 0;
    for (int size : blocks) {
      root.block(start, start, size, size) = SquareRoot(cov.block(start, start, size, size), o.square_root);
      start += size;
    }
    CHIRO_CHECK_EQ(start, n, "covariance blocks must cover the state");
  }
  const Eigen::MatrixXd spread = std::sqrt(nd + lambda) * root;
  s.points.resize(n, 2 * n + 1);
  s.points.col(0) = mean;
  s.points.middleCols(1, n) = spread.colwise() + mean;
  s.points.rightCols(n) = (-spread).colwise() + mean;
  return s;
}

}  // namespace chiro::filter

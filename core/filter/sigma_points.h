// Sigma points of the unscented transform.
//
// For a state of size n with mean x and covariance P, the 2n + 1 points are
//   X_0 = x,  X_i = x + c S_i,  X_{n+i} = x - c S_i   (S_i: column i of a square root of P)
// with c = sqrt(n + lambda) and weights
//   wm_0 = lambda / (n + lambda),  wc_0 = wm_0 + 1 - alpha^2 + beta,  w_i = 1 / (2 (n + lambda)).
// kAuthors (default): lambda fixed (2), alpha 0.25, beta 2, as in the authors' code
//   (for n = 51: wm_0 = 0.037736, wc_0 = 2.975236, w_i = 0.009434).
// kMerwe: the scaled set of van der Merwe, lambda = alpha^2 (n + kappa) - n.
// The square root is symmetric (S = V sqrt(D) V^T, S S = P; the authors' sqrtm)
// or a Cholesky factor (S S^T = P), with a growing jitter when P is not quite
// positive definite and the symmetric root as the last resort.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/util/expected.h"

namespace chiro::filter {

enum class SigmaWeights { kAuthors, kMerwe };
enum class MatrixSquareRoot { kSymmetric, kCholesky };

struct SigmaPointOptions {
  SigmaWeights weights = SigmaWeights::kAuthors;
  double lambda = 2;  // kAuthors
  double alpha = 0.25;
  double beta = 2;
  double kappa = 0;  // kMerwe
  MatrixSquareRoot square_root = MatrixSquareRoot::kSymmetric;

  // Every parameter finite; alpha in (0, 1]; beta, lambda and kappa not negative (so n + lambda > 0 for any n).
  util::Status Check() const;
};

struct SigmaPoints {
  Eigen::MatrixXd points;  // n x (2n + 1), column 0 is the mean
  Eigen::VectorXd wm, wc;
};

// A square root of a symmetric positive semi-definite matrix, as chosen.
Eigen::MatrixXd SquareRoot(const Eigen::MatrixXd& P, MatrixSquareRoot kind);

// blocks: sizes of the diagonal blocks of a block-diagonal cov (empty: one block);
// each block gets its own square root, which is the root of the whole.
SigmaPoints MakeSigmaPoints(const Eigen::VectorXd& mean, const Eigen::MatrixXd& cov, const SigmaPointOptions& options,
                            const std::vector<int>& blocks = {});

}  // namespace chiro::filter

// Fitting a GPDM: PCA start, then L-BFGS on X and the log hyperparameters,
// alternating with the closed-form refresh of w (docs/gpdm.md, "How the reference code fits").
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/gpdm/model.h"
#include "core/gpdm/objective.h"
#include "core/util/expected.h"
#include "core/util/progress.h"

namespace chiro::gpdm {

struct TrainOptions {
  int latent_dim = 3;
  std::optional<double> balance;  // lambda; nullopt: D / q (balanced GPDM)
  DynamicsOrder order = DynamicsOrder::kFirst;
  bool difference_outputs = false;
  int max_iterations = 2000;       // L-BFGS iterations over all rounds
  int iterations_per_round = 100;  // w is refreshed between rounds
  double tolerance = 1e-7;         // stop when a round changes E by less than this, relatively

  util::Status Check() const;
};

struct TrainSummary {
  int iterations = 0;   // L-BFGS iterations
  int rounds = 0;       // w refreshes
  ObjectiveTerms initial, final;
  double seconds = 0;
  std::string stop_reason;
  bool converged = false;
};

// Validates the data (N x D poses, finite; segments: first rows, 0-based) and
// fits a model. Fails with a message on bad input; a cancelled run returns the
// model as it stood.
util::Expected<Model> Train(const Eigen::MatrixXd& poses, const std::vector<int>& segments, const TrainOptions& options,
                            TrainSummary& summary, const util::ProgressCallback& progress = {},
                            const util::CancelToken* cancel = nullptr);

// Whitened PCA: X = Yc U(:, 1:q) diag(1 / sqrt(v_1..q)), v the covariance's eigenvalues.
Eigen::MatrixXd PcaLatents(const Eigen::MatrixXd& centred, int latent_dim);

}  // namespace chiro::gpdm

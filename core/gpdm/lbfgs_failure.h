// Which exceptions of LBFGS++ (0.1, Debian 12) mean "the line search failed" rather than a bug.
// Its line search throws std::runtime_error when the step leaves [min_step, max_step] or the trials run
// out, and std::logic_error when the L-BFGS direction points uphill (its curvature memory is not positive
// definite on a non-convex objective); its other exceptions are std::invalid_argument, for parameters out
// of range, which are our bugs and must propagate.
#pragma once

#include <exception>

namespace chiro::gpdm {

bool IsLineSearchFailure(const std::exception& error);

}  // namespace chiro::gpdm

// Central finite differences, the independent check of every analytic derivative in the tests:
//   EXPECT_TRUE(test::DerivativesAgree(analytic, test::NumericJacobian(f, x), 1e-6));
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <functional>

namespace chiro::test {

using VectorFunction = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;
using ScalarFunction = std::function<double(const Eigen::VectorXd&)>;

// Column i is (f(x + h e_i) - f(x - h e_i)) / 2h: error O(h^2) plus rounding of order |f| eps / h.
Eigen::MatrixXd NumericJacobian(const VectorFunction& f, const Eigen::VectorXd& x, double h = 1e-6);
// The gradient of a scalar function, as a column.
Eigen::VectorXd NumericGradient(const ScalarFunction& f, const Eigen::VectorXd& x, double h = 1e-6);

// Every entry within tolerance relative to the numeric one: |analytic - numeric| <= tolerance (1 + |numeric|),
// so entries near zero are held to an absolute tolerance. A failure names the worst entry and both values.
::testing::AssertionResult DerivativesAgree(const Eigen::MatrixXd& analytic, const Eigen::MatrixXd& numeric,
                                            double tolerance);

}  // namespace chiro::test

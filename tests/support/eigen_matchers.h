// EigenNear(expected, tolerance): a GMock matcher for Eigen matrices and vectors (and expressions of them),
// true when the sizes agree and every entry is within tolerance of the expected one. A failure prints both
// matrices and the largest difference with its place:
//   EXPECT_THAT(camera.Project(x), test::EigenNear(Eigen::Vector2d(640, 360), 1e-9));
#pragma once

#include <gmock/gmock.h>

#include <Eigen/Core>
#include <ostream>

namespace chiro::test {

class EigenNearMatcher {
 public:
  EigenNearMatcher(Eigen::MatrixXd expected, double tolerance);

  template <typename Derived>
  bool MatchAndExplain(const Eigen::MatrixBase<Derived>& actual, ::testing::MatchResultListener* listener) const {
    return Compare(actual.template cast<double>().eval(), listener);
  }
  void DescribeTo(std::ostream* os) const;
  void DescribeNegationTo(std::ostream* os) const;

 private:
  bool Compare(const Eigen::MatrixXd& actual, ::testing::MatchResultListener* listener) const;

  Eigen::MatrixXd expected_;
  double tolerance_;
};

inline ::testing::PolymorphicMatcher<EigenNearMatcher> EigenNear(const Eigen::MatrixXd& expected, double tolerance) {
  return ::testing::MakePolymorphicMatcher(EigenNearMatcher(expected, tolerance));
}

}  // namespace chiro::test

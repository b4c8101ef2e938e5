#include "core/math/assignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace chiro::math {
namespace {

constexpr double kNone = 5;  // the cost of leaving a row unassigned in the hand-made cases

// The least total over every assignment (each row a distinct column or none, no forbidden pair), by search.
double BruteForceCost(const Eigen::MatrixXd& cost, double unassigned, int row, std::vector<bool>& taken) {
  if (row == cost.rows()) return 0;
  double best = unassigned + BruteForceCost(cost, unassigned, row + 1, taken);
  for (int c = 0; c < cost.cols(); ++c) {
    if (taken[c] || cost(row, c) == kForbidden) continue;
    taken[c] = true;
    best = std::min(best, cost(row, c) + BruteForceCost(cost, unassigned, row + 1, taken));
    taken[c] = false;
  }
  return best;
}

// The assignment is one (distinct columns, no forbidden pair) and its total is the one reported.
void ExpectConsistent(const Eigen::MatrixXd& cost, double unassigned, const Assignment& a) {
  ASSERT_EQ(a.column_of_row.size(), static_cast<size_t>(cost.rows()));
  std::vector<bool> taken(cost.cols(), false);
  double total = 0;
  for (int r = 0; r < cost.rows(); ++r) {
    const int c = a.column_of_row[r];
    if (c < 0) {
      total += unassigned;
      continue;
    }
    ASSERT_LT(c, cost.cols());
    EXPECT_FALSE(taken[c]) << "column " << c << " assigned twice";
    EXPECT_NE(cost(r, c), kForbidden) << "row " << r << " took forbidden column " << c;
    taken[c] = true;
    total += cost(r, c);
  }
  EXPECT_NEAR(total, a.total_cost, 1e-9);
}

// A rows x cols matrix of costs uniform in [lowest, lowest + 10), each pair forbidden with probability forbid_share.
Eigen::MatrixXd RandomCosts(std::mt19937& rng, int rows, int cols, double forbid_share, double lowest) {
  std::uniform_real_distribution<double> uniform(0, 1);
  Eigen::MatrixXd cost(rows, cols);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) cost(r, c) = uniform(rng) < forbid_share ? kForbidden : 10 * uniform(rng) + lowest;
  }
  return cost;
}

TEST(SolveAssignment, MatchesBruteForceOnRandomMatricesUpTo6x6) {
  std::mt19937 rng(15);
  std::uniform_int_distribution<int> size(0, 6);
  std::uniform_real_distribution<double> uniform(0, 1);
  int forbidden_seen = 0, unassigned_seen = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int rows = size(rng), cols = size(rng);
    const double forbid_share = 0.5 * uniform(rng);
    const Eigen::MatrixXd cost = RandomCosts(rng, rows, cols, forbid_share, -1);
    const double unassigned = 8 * uniform(rng) - 0.5;
    const Assignment a = SolveAssignment(cost, unassigned);
    SCOPED_TRACE(testing::Message() << "trial " << trial << ", " << rows << "x" << cols << "\n" << cost);
    ExpectConsistent(cost, unassigned, a);
    std::vector<bool> taken(cols, false);
    EXPECT_NEAR(a.total_cost, BruteForceCost(cost, unassigned, 0, taken), 1e-9);
    forbidden_seen += (cost.array() == kForbidden).count() > 0;
    unassigned_seen += std::count(a.column_of_row.begin(), a.column_of_row.end(), -1) > 0;
  }
  // The random cases exercise both features, not only complete matchings.
  EXPECT_GT(forbidden_seen, 1000);
  EXPECT_GT(unassigned_seen, 500);
}

TEST(SolveAssignment, TwoPredictionsSharingOneBlobGiveItToTheNearer) {
  Eigen::MatrixXd cost(2, 1);
  cost << 2.5, 0.8;
  const Assignment a = SolveAssignment(cost, kNone);
  EXPECT_EQ(a.column_of_row, (std::vector<int>{-1, 0}));
  EXPECT_DOUBLE_EQ(a.total_cost, 0.8 + kNone);
}

TEST(SolveAssignment, OneGateHoldingTwoBlobsTakesTheNearer) {
  Eigen::MatrixXd cost(1, 2);
  cost << 3.1, 0.4;
  EXPECT_EQ(SolveAssignment(cost, kNone).column_of_row, (std::vector<int>{1}));
}

TEST(SolveAssignment, SettlesContentionGloballyWhereGreedyWouldNot) {
  // Row 0 is nearest blob 0, but only blob 0 lies in row 1's gate: the optimum gives row 0 its second choice.
  Eigen::MatrixXd cost(2, 2);
  cost << 1, 2, 1.5, kForbidden;
  const Assignment a = SolveAssignment(cost, kNone);
  EXPECT_EQ(a.column_of_row, (std::vector<int>{1, 0}));
  EXPECT_DOUBLE_EQ(a.total_cost, 3.5);
}

TEST(SolveAssignment, LeavesARowUnassignedWhenThatIsCheaper) {
  // Taking blob 0 from row 0 costs row 0 more (4 - 1) than row 1 gains by it (kNone - 4.5 = 0.5).
  Eigen::MatrixXd cost(2, 2);
  cost << 1, 4, 4.5, kForbidden;
  EXPECT_EQ(SolveAssignment(cost, kNone).column_of_row, (std::vector<int>{0, -1}));
}

TEST(SolveAssignment, AnAllForbiddenRowStaysUnassigned) {
  Eigen::MatrixXd cost(3, 2);
  cost << 1, 2, kForbidden, kForbidden, 2, 1;
  const Assignment a = SolveAssignment(cost, kNone);
  EXPECT_EQ(a.column_of_row, (std::vector<int>{0, -1, 1}));
  EXPECT_DOUBLE_EQ(a.total_cost, 2 + kNone);
}

TEST(SolveAssignment, RectangularBothWays) {
  Eigen::MatrixXd wide(2, 4);  // more blobs than predictions
  wide << 3, 1, 2, 4, 2, 1.5, 4, 3;
  const Assignment w = SolveAssignment(wide, kNone);
  EXPECT_EQ(w.column_of_row, (std::vector<int>{1, 0}));
  EXPECT_DOUBLE_EQ(w.total_cost, 3);
  const Assignment t = SolveAssignment(wide.transpose(), kNone);  // more predictions than blobs
  EXPECT_EQ(t.column_of_row, (std::vector<int>{1, 0, -1, -1}));
  EXPECT_DOUBLE_EQ(t.total_cost, 3 + 2 * kNone);
}

TEST(SolveAssignment, NoRowsOrNoColumns) {
  EXPECT_TRUE(SolveAssignment(Eigen::MatrixXd(0, 3), kNone).column_of_row.empty());
  const Assignment a = SolveAssignment(Eigen::MatrixXd(2, 0), kNone);
  EXPECT_EQ(a.column_of_row, (std::vector<int>{-1, -1}));
  EXPECT_DOUBLE_EQ(a.total_cost, 2 * kNone);
}

// Each alternative against an independent solve of the matrix with that pair forbidden, up to 12 x 12 (where a
// 2-row group of gates shares blobs, and larger ones like a body's cluster in a far view).
TEST(SolveAssignmentWithAlternatives, EachAlternativeIsTheBestWithThatPairForbidden) {
  std::mt19937 rng(16);
  std::uniform_int_distribution<int> size(0, 12);
  std::uniform_real_distribution<double> uniform(0, 1);
  int alternatives = 0, column_taken_by_other = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const int rows = size(rng), cols = size(rng);
    const double forbid_share = 0.6 * uniform(rng);
    const Eigen::MatrixXd cost = RandomCosts(rng, rows, cols, forbid_share, -4);
    const double unassigned = 6 * uniform(rng) - 1;
    const AssignmentAlternatives found = SolveAssignmentWithAlternatives(cost, unassigned);
    SCOPED_TRACE(testing::Message() << "trial " << trial << ", " << rows << "x" << cols << "\n" << cost);
    EXPECT_NEAR(found.best.total_cost, SolveAssignment(cost, unassigned).total_cost, 1e-9);
    ASSERT_EQ(found.without_pair.size(), static_cast<size_t>(rows));
    for (int r = 0; r < rows; ++r) {
      const int c = found.best.column_of_row[static_cast<size_t>(r)];
      if (c < 0) {
        EXPECT_EQ(found.without_pair[static_cast<size_t>(r)].column_of_row, found.best.column_of_row);
        continue;
      }
      Eigen::MatrixXd without = cost;
      without(r, c) = kForbidden;
      const Assignment& alternative = found.without_pair[static_cast<size_t>(r)];
      ExpectConsistent(without, unassigned, alternative);
      EXPECT_NEAR(alternative.total_cost, SolveAssignment(without, unassigned).total_cost, 1e-9) << "row " << r;
      ++alternatives;
      column_taken_by_other += std::count(alternative.column_of_row.begin(), alternative.column_of_row.end(), c) > 0;
    }
  }
  EXPECT_GT(alternatives, 2000);
  EXPECT_GT(column_taken_by_other, 500) << "the cases where another row takes the freed column are exercised";
}

TEST(SolveAssignmentDeathTest, ANanCostIsTheCallersBug) {
  Eigen::MatrixXd cost(1, 1);
  cost << std::nan("");
  EXPECT_DEATH(SolveAssignment(cost, kNone), "finite or kForbidden");
}

}  // namespace
}  // namespace chiro::math

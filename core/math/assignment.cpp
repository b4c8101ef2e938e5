#include "core/math/assignment.h"

#include <cmath>

#include "core/util/check.h"

namespace chiro::math {
namespace {

// The square minimum-cost perfect matching (all costs finite), in the classic shortest-augmenting-path form with
// row and column potentials u, v; index 0 is the virtual start column, rows and columns are 1-based. The state
// after the last row is optimal with every matched pair tight, so forbidding one matched pair and adding its row
// back is one more augmenting path: that is how the alternatives are found.
class SquareMatching {
 public:
  explicit SquareMatching(Eigen::MatrixXd a)
      : a_(std::move(a)),
        n_(static_cast<int>(a_.rows())),
        u_(n_ + 1, 0),
        v_(n_ + 1, 0),
        row_of_col_(n_ + 1, 0),
        way_(n_ + 1, 0) {
    for (int i = 1; i <= n_; ++i) AddRow(i);
  }

  // The same matching with the pair (row, its column) made to cost `cost` and the row matched again.
  SquareMatching Without(int row, double cost) const {
    SquareMatching other = *this;
    const int col = ColumnOfRow()[static_cast<size_t>(row)];
    other.a_(row, col) = cost;
    other.row_of_col_[static_cast<size_t>(col + 1)] = 0;
    other.AddRow(row + 1);
    return other;
  }

  // For each row (0-based) its column (0-based).
  std::vector<int> ColumnOfRow() const {
    std::vector<int> col_of_row(static_cast<size_t>(n_), -1);
    for (int j = 1; j <= n_; ++j) col_of_row[static_cast<size_t>(row_of_col_[static_cast<size_t>(j)] - 1)] = j - 1;
    return col_of_row;
  }

 private:
  // Row i joins the matching: grow the tree of alternating paths from it until it reaches a free column, then
  // flip the path.
  void AddRow(int i) {
    const double inf = std::numeric_limits<double>::infinity();
    row_of_col_[0] = i;
    int j0 = 0;
    std::vector<double> min_to(static_cast<size_t>(n_ + 1), inf);
    std::vector<bool> used(static_cast<size_t>(n_ + 1), false);
    do {
      used[static_cast<size_t>(j0)] = true;
      const int i0 = row_of_col_[static_cast<size_t>(j0)];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n_; ++j) {
        if (used[static_cast<size_t>(j)]) continue;
        const double reduced = a_(i0 - 1, j - 1) - u_[static_cast<size_t>(i0)] - v_[static_cast<size_t>(j)];
        if (reduced < min_to[static_cast<size_t>(j)]) {
          min_to[static_cast<size_t>(j)] = reduced;
          way_[static_cast<size_t>(j)] = j0;
        }
        if (min_to[static_cast<size_t>(j)] < delta) {
          delta = min_to[static_cast<size_t>(j)];
          j1 = j;
        }
      }
      for (int j = 0; j <= n_; ++j) {
        if (used[static_cast<size_t>(j)]) {
          u_[static_cast<size_t>(row_of_col_[static_cast<size_t>(j)])] += delta;
          v_[static_cast<size_t>(j)] -= delta;
        } else {
          min_to[static_cast<size_t>(j)] -= delta;
        }
      }
      j0 = j1;
    } while (row_of_col_[static_cast<size_t>(j0)] != 0);
    do {
      const int j1 = way_[static_cast<size_t>(j0)];
      row_of_col_[static_cast<size_t>(j0)] = row_of_col_[static_cast<size_t>(j1)];
      j0 = j1;
    } while (j0 != 0);
  }

  Eigen::MatrixXd a_;
  int n_;
  std::vector<double> u_, v_;
  std::vector<int> row_of_col_, way_;  // row_of_col_[j]: the row (1-based) matched to column j
};

void CheckCosts(const Eigen::MatrixXd& cost, double unassigned_cost) {
  CHIRO_CHECK(std::isfinite(unassigned_cost), "the unassigned cost must be finite");
  for (Eigen::Index r = 0; r < cost.rows(); ++r)
    for (Eigen::Index c = 0; c < cost.cols(); ++c)
      CHIRO_CHECK(std::isfinite(cost(r, c)) || cost(r, c) == kForbidden, "costs must be finite or kForbidden");
}

// Any matching costs at least -magnitude and leaving every row unassigned at most magnitude, so a matching with a
// pair above 3 * magnitude (at least 2 * magnitude + 1 in total) is never the optimum.
double ForbiddenCost(const Eigen::MatrixXd& cost, double unassigned_cost) {
  double magnitude = std::abs(unassigned_cost) * static_cast<double>(cost.rows());
  for (Eigen::Index r = 0; r < cost.rows(); ++r)
    for (Eigen::Index c = 0; c < cost.cols(); ++c)
      if (std::isfinite(cost(r, c))) magnitude += std::abs(cost(r, c));
  return 3 * magnitude + 1;
}

// Every row may also take one of `rows` "no column" dummies at unassigned_cost, and every real column one of `cols`
// dummy rows at cost 0.
Eigen::MatrixXd SquareProblem(const Eigen::MatrixXd& cost, double unassigned_cost, double forbidden) {
  const Eigen::Index rows = cost.rows(), cols = cost.cols(), n = rows + cols;
  Eigen::MatrixXd square = Eigen::MatrixXd::Zero(n, n);
  square.topLeftCorner(rows, cols) = cost.unaryExpr([&](double x) { return std::isfinite(x) ? x : forbidden; });
  square.topRightCorner(rows, rows).setConstant(unassigned_cost);
  return square;
}

Assignment FromSquare(const std::vector<int>& matched, const Eigen::MatrixXd& cost, double unassigned_cost) {
  Assignment result;
  result.column_of_row.assign(static_cast<size_t>(cost.rows()), -1);
  for (Eigen::Index r = 0; r < cost.rows(); ++r) {
    const int c = matched[static_cast<size_t>(r)];
    if (c < cost.cols() && std::isfinite(cost(r, c))) {
      result.column_of_row[static_cast<size_t>(r)] = c;
      result.total_cost += cost(r, c);
    } else {
      result.total_cost += unassigned_cost;
    }
  }
  return result;
}

}  // namespace

Assignment SolveAssignment(const Eigen::MatrixXd& cost, double unassigned_cost) {
  CheckCosts(cost, unassigned_cost);
  const SquareMatching matching(SquareProblem(cost, unassigned_cost, ForbiddenCost(cost, unassigned_cost)));
  return FromSquare(matching.ColumnOfRow(), cost, unassigned_cost);
}

AssignmentAlternatives SolveAssignmentWithAlternatives(const Eigen::MatrixXd& cost, double unassigned_cost) {
  CheckCosts(cost, unassigned_cost);
  const double forbidden = ForbiddenCost(cost, unassigned_cost);
  const SquareMatching matching(SquareProblem(cost, unassigned_cost, forbidden));
  AssignmentAlternatives result{FromSquare(matching.ColumnOfRow(), cost, unassigned_cost), {}};
  for (Eigen::Index r = 0; r < cost.rows(); ++r) {
    const int c = result.best.column_of_row[static_cast<size_t>(r)];
    if (c < 0) {
      result.without_pair.push_back(result.best);
      continue;
    }
    Eigen::MatrixXd without = cost;
    without(r, c) = kForbidden;
    result.without_pair.push_back(
        FromSquare(matching.Without(static_cast<int>(r), forbidden).ColumnOfRow(), without, unassigned_cost));
  }
  return result;
}

}  // namespace chiro::math

#include "core/math/assignment.h"

#include <cmath>

#include "core/util/check.h"

namespace chiro::math {
namespace {

// The square minimum-cost perfect matching of `a` (all finite): for each row its column. The classic
// shortest-augmenting-path form with row and column potentials u, v; index 0 is the virtual start column.
std::vector<int> SolveSquare(const Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0), v(n + 1, 0);
  std::vector<int> row_of_col(n + 1, 0), way(n + 1, 0);  // row_of_col[j]: the row (1-based) matched to column j
  for (int i = 1; i <= n; ++i) {
    row_of_col[0] = i;
    int j0 = 0;
    std::vector<double> min_to(n + 1, inf);
    std::vector<bool> used(n + 1, false);
    do {  // grow the tree of alternating paths from row i until it reaches a free column
      used[j0] = true;
      const int i0 = row_of_col[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double reduced = a(i0 - 1, j - 1) - u[i0] - v[j];
        if (reduced < min_to[j]) {
          min_to[j] = reduced;
          way[j] = j0;
        }
        if (min_to[j] < delta) {
          delta = min_to[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[j]) {
          u[row_of_col[j]] += delta;
          v[j] -= delta;
        } else {
          min_to[j] -= delta;
        }
      }
      j0 = j1;
    } while (row_of_col[j0] != 0);
    do {  // flip the path
      const int j1 = way[j0];
      row_of_col[j0] = row_of_col[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> col_of_row(n, -1);
  for (int j = 1; j <= n; ++j) col_of_row[row_of_col[j] - 1] = j - 1;
  return col_of_row;
}

}  // namespace

Assignment SolveAssignment(const Eigen::MatrixXd& cost, double unassigned_cost) {
  CHIRO_CHECK(std::isfinite(unassigned_cost), "the unassigned cost must be finite");
  const int rows = static_cast<int>(cost.rows()), cols = static_cast<int>(cost.cols());
  double magnitude = std::abs(unassigned_cost) * rows;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double x = cost(r, c);
      CHIRO_CHECK(std::isfinite(x) || x == kForbidden, "costs must be finite or kForbidden");
      if (std::isfinite(x)) magnitude += std::abs(x);
    }
  }
  // Any matching costs at least -magnitude and leaving every row unassigned at most magnitude, so a matching
  // with a pair above 3 * magnitude (at least 2 * magnitude + 1 in total) is never the optimum.
  const double forbidden = 3 * magnitude + 1;
  const int n = rows + cols;
  Eigen::MatrixXd square = Eigen::MatrixXd::Zero(n, n);
  square.topLeftCorner(rows, cols) = cost.unaryExpr([&](double x) { return std::isfinite(x) ? x : forbidden; });
  square.topRightCorner(rows, rows).setConstant(unassigned_cost);
  const std::vector<int> matched = SolveSquare(square);
  Assignment result;
  result.column_of_row.assign(rows, -1);
  for (int r = 0; r < rows; ++r) {
    const int c = matched[r];
    if (c < cols && std::isfinite(cost(r, c))) {
      result.column_of_row[r] = c;
      result.total_cost += cost(r, c);
    } else {
      result.total_cost += unassigned_cost;
    }
  }
  return result;
}

}  // namespace chiro::math

// One global assignment: rows to columns at the least total cost (the Hungarian method, Kuhn-Munkres with
// potentials, O(n^3)).
//
// The cost matrix may be rectangular; a pair of cost kForbidden (+infinity) is never made, and a row may stay
// unassigned at a fixed `unassigned_cost`. That is solved as a square problem: every row may also take one of
// `rows` "no column" dummies at unassigned_cost, and every real column one of `cols` dummy rows at cost 0, so
// a complete matching always exists and forbidden pairs become a cost larger than leaving every row alone.
// Auto-labelling settles contention inside one camera with it: predictions (rows) against blobs (columns),
// the Mahalanobis cost of a blob inside a prediction's gate, pairs outside the gate forbidden, and "no blob"
// at the gate's own cost.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

namespace chiro::math {

inline constexpr double kForbidden = std::numeric_limits<double>::infinity();

struct Assignment {
  std::vector<int> column_of_row;  // -1: the row stays unassigned
  double total_cost = 0;           // the assigned pairs' costs plus unassigned_cost for each unassigned row
};

// `cost` holds finite values or kForbidden (no NaN, no -infinity); unassigned_cost is finite. A caller bug
// otherwise (aborts with a message). Of equal totals, one is returned.
Assignment SolveAssignment(const Eigen::MatrixXd& cost, double unassigned_cost);

// The best assignment, and for each row the best assignment without that row's pair in it (the pair forbidden;
// for a row the best leaves unassigned, the best itself): how much worse each pair's loss is, and who takes its
// column then. Each alternative is one augmenting path from the best one's potentials, O(n^2), not a new solve.
struct AssignmentAlternatives {
  Assignment best;
  std::vector<Assignment> without_pair;  // per row
};
AssignmentAlternatives SolveAssignmentWithAlternatives(const Eigen::MatrixXd& cost, double unassigned_cost);

}  // namespace chiro::math

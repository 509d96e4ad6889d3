#include "track/min_cost_assignment.hpp"

#include <cstddef>
#include <limits>

namespace mrt::track {

// Shortest augmenting paths, one row at a time, with row and column
// potentials u, v (1-based, column 0 the virtual start).
const std::vector<int> &MinCostAssignment::solve(const std::vector<double> &cost, int n) {
  const double inf = std::numeric_limits<double>::infinity();
  u_.assign(size_t(n) + 1, 0.0);
  v_.assign(size_t(n) + 1, 0.0);
  col_row_.assign(size_t(n) + 1, 0);
  way_.assign(size_t(n) + 1, 0);
  for (int i = 1; i <= n; ++i) {
    col_row_[0] = i;
    int j0 = 0;
    min_to_.assign(size_t(n) + 1, inf);
    used_.assign(size_t(n) + 1, 0);
    do {
      used_[size_t(j0)] = 1;
      const int i0 = col_row_[size_t(j0)];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used_[size_t(j)]) continue;
        const double reduced = cost[size_t(i0 - 1) * size_t(n) + size_t(j - 1)] - u_[size_t(i0)] - v_[size_t(j)];
        if (reduced < min_to_[size_t(j)]) {
          min_to_[size_t(j)] = reduced;
          way_[size_t(j)] = j0;
        }
        if (min_to_[size_t(j)] < delta) {
          delta = min_to_[size_t(j)];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used_[size_t(j)]) {
          u_[size_t(col_row_[size_t(j)])] += delta;
          v_[size_t(j)] -= delta;
        } else {
          min_to_[size_t(j)] -= delta;
        }
      }
      j0 = j1;
    } while (col_row_[size_t(j0)] != 0);
    do {
      const int j1 = way_[size_t(j0)];
      col_row_[size_t(j0)] = col_row_[size_t(j1)];
      j0 = j1;
    } while (j0 != 0);
  }
  row_col_.assign(size_t(n), -1);
  for (int j = 1; j <= n; ++j)
    if (col_row_[size_t(j)] > 0) row_col_[size_t(col_row_[size_t(j)] - 1)] = j - 1;
  return row_col_;
}

}  // namespace mrt::track

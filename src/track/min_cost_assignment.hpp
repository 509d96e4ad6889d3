// The minimum-cost perfect assignment of a dense square cost matrix (the
// Hungarian method with potentials, O(n^3)). The association solves each
// small group of tracks and poses that compete through their gates with it.
#pragma once

#include <vector>

namespace mrt::track {

class MinCostAssignment {
 public:
  // cost is n x n, row-major; returns, per row, the column it is assigned.
  // Scratch space is kept from call to call.
  const std::vector<int> &solve(const std::vector<double> &cost, int n);

 private:
  std::vector<double> u_, v_, min_to_;
  std::vector<int> col_row_, way_, row_col_;
  std::vector<char> used_;
};

}  // namespace mrt::track

#include "detect/circle_offsets.hpp"

#include <cmath>
#include <cstdlib>

namespace mrt::detect {

std::vector<cl_short2> circle_offsets(float radius, int n) {
  std::vector<cl_short2> out(static_cast<size_t>(n));
  const double two_pi = 6.283185307179586;
  for (int k = 0; k < n; ++k) {
    double a = two_pi * k / n;
    out[k].s[0] = static_cast<cl_short>(std::lround(radius * std::cos(a)));
    out[k].s[1] = static_cast<cl_short>(std::lround(radius * std::sin(a)));
  }
  return out;
}

int max_offset(const std::vector<cl_short2> &offsets) {
  int m = 0;
  for (const auto &o : offsets) {
    m = std::max(m, std::abs(static_cast<int>(o.s[0])));
    m = std::max(m, std::abs(static_cast<int>(o.s[1])));
  }
  return m;
}

}  // namespace mrt::detect

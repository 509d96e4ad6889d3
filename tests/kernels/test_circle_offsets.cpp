// detect::circle_offsets feeds both the CSW / CHT kernels and their host
// reference (tests/reference), so a wrong table would pass every kernel
// test. Checked here against constructions of its own: REFERENCE.md's
// example table written out, and, for the radii the pipeline uses (the
// voting circle of 0.92 R, full resolution and downscaled), a search over
// every integer offset of a box for the one nearest each sample angle.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "detect/circle_offsets.hpp"

namespace {

struct Point {
  int x, y;
  bool operator==(const Point &o) const { return x == o.x && y == o.y; }
};

std::vector<Point> table(float radius, int n) {
  std::vector<Point> out;
  for (const cl_short2 &o : mrt::detect::circle_offsets(radius, n)) out.push_back({o.s[0], o.s[1]});
  return out;
}

// For each of n angles 2 pi k / n (k = 0 first, counter-clockwise in
// x-right, y-down grid terms: +x, then +y), the integer offset nearest to
// the circle point, found by trying every offset in the box around the
// circle. A tie (a circle point half-way between grid points) is an error:
// the definition would depend on a rounding rule.
std::vector<Point> nearest_by_search(double radius, int n) {
  const int box = static_cast<int>(std::ceil(radius)) + 1;
  std::vector<Point> out;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    const double px = radius * std::cos(a), py = radius * std::sin(a);
    Point best{0, 0};
    double best_d = 1e30, second_d = 1e30;
    for (int y = -box; y <= box; ++y)
      for (int x = -box; x <= box; ++x) {
        const double d = std::hypot(x - px, y - py);
        if (d < best_d) {
          second_d = best_d;
          best_d = d;
          best = {x, y};
        } else if (d < second_d) {
          second_d = d;
        }
      }
    INFO("radius " << radius << " angle " << k << " of " << n);
    REQUIRE(second_d - best_d > 1e-6);
    out.push_back(best);
  }
  return out;
}

}  // namespace

TEST_CASE("circle offsets: REFERENCE.md's 16 points of radius 13", "[detect][offsets]") {
  // REFERENCE.md step 6: "16 points of a radius-13 circle: x offsets 12, 9,
  // 5, 0, -5, -9, -12, -13, ...", i.e. every 22.5 degrees starting from +x.
  const std::vector<Point> want = {{13, 0},  {12, 5},   {9, 9},    {5, 12},  {0, 13},  {-5, 12},
                                   {-9, 9},  {-12, 5},  {-13, 0},  {-12, -5}, {-9, -9}, {-5, -12},
                                   {0, -13}, {5, -12},  {9, -9},   {12, -5}};
  CHECK(table(13.0f, 16) == want);
}

TEST_CASE("circle offsets: the nearest grid point of each angle, at the voting radii", "[detect][offsets]") {
  // The voting circle is 0.92 R (the Sobel band's mid-line, src/api/
  // params.cpp), in detection-grid pixels: R / step with step 1 or 2.
  for (double R : {9.0, 11.0, 13.0, 15.0, 17.0, 21.0, 26.0})
    for (int step : {1, 2})
      for (int n : {16, 32}) {
        const float radius = static_cast<float>(0.92 * R / step);
        INFO("R " << R << " step " << step << " n " << n << " radius " << radius);
        const auto got = table(radius, n);
        REQUIRE(got.size() == size_t(n));
        CHECK(got == nearest_by_search(radius, n));
        // From the definition, whatever the construction: every point
        // within half a pixel in x and y of the circle (so within
        // sqrt(2) / 2 of it), and the table a quarter-turn symmetric.
        int max = 0;
        for (int k = 0; k < n; ++k) {
          const Point &p = got[k];
          CHECK(std::abs(std::hypot(p.x, p.y) - radius) <= std::sqrt(0.5) + 1e-9);
          const Point &q = got[(k + n / 4) % n];
          CHECK(q == Point{-p.y, p.x});
          max = std::max({max, std::abs(p.x), std::abs(p.y)});
        }
        CHECK(mrt::detect::max_offset(mrt::detect::circle_offsets(radius, n)) == max);
        CHECK(max == static_cast<int>(std::lround(radius)));
      }
}

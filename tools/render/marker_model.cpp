#include "marker_model.hpp"

#include <cmath>

namespace mrt::render {
namespace {

constexpr double kRingInner = 0.84;
constexpr double kCellSide = 0.20;
constexpr double kCellStart = -0.16;  // x of the column 0 edge nearest the pentagon

// Convex pentagon, in MARKER.md's vertex order.
constexpr double kPent[5][2] = {{0.74, 0.0}, {0.32, 0.46}, {0.0, 0.46}, {0.0, -0.46}, {0.32, -0.46}};

bool in_pentagon(double u, double v) {
  // Inside a convex polygon = on the same side of every edge; checking that
  // the cross products share a sign works for either vertex orientation.
  int pos = 0, neg = 0;
  for (int i = 0; i < 5; ++i) {
    const double* a = kPent[i];
    const double* b = kPent[(i + 1) % 5];
    double c = (b[0] - a[0]) * (v - a[1]) - (b[1] - a[1]) * (u - a[0]);
    if (c > 0) ++pos;
    if (c < 0) ++neg;
  }
  return pos == 0 || neg == 0;
}

}  // namespace

int barcode_bit_at(double u, double v) {
  if (v < -kCellSide || v > kCellSide) return -1;
  double col = (kCellStart - u) / kCellSide;  // 0..3 across the three columns
  if (col < 0 || col > 3) return -1;
  int c = col >= 3 ? 2 : static_cast<int>(col);
  int row = v < 0 ? 0 : 1;
  return 3 * row + c;
}

void barcode_cell_centre(int bit, double& u, double& v) {
  int row = bit / 3, c = bit % 3;
  u = kCellStart - kCellSide * (c + 0.5);
  v = row == 0 ? -0.5 * kCellSide : 0.5 * kCellSide;
}

MarkerPart marker_part_at(double u, double v, int id) {
  double r2 = u * u + v * v;
  if (r2 > 1.0) return MarkerPart::Outside;
  if (r2 >= kRingInner * kRingInner) return MarkerPart::Ring;
  if (in_pentagon(u, v)) return MarkerPart::Pentagon;
  int bit = barcode_bit_at(u, v);
  if (bit >= 0) return ((id >> bit) & 1) ? MarkerPart::CellBlack : MarkerPart::CellWhite;
  return MarkerPart::Disc;
}

bool marker_part_colour(MarkerPart part, mrt_color ring, Rgb& out) {
  switch (part) {
    case MarkerPart::Outside:
      return false;
    case MarkerPart::Ring:
      out = ring == MRT_COLOR_BLUE ? Rgb{40, 60, 220} : Rgb{220, 40, 40};
      return true;
    case MarkerPart::Disc:
    case MarkerPart::CellWhite:
      out = {235, 235, 235};
      return true;
    case MarkerPart::Pentagon:
    case MarkerPart::CellBlack:
      out = {25, 25, 25};
      return true;
  }
  return false;
}

void marker_to_image(double cx, double cy, double heading, double radius, double u, double v,
                     double& x, double& y) {
  double c = std::cos(heading), s = std::sin(heading);
  x = cx + radius * (u * c - v * s);
  y = cy + radius * (u * s + v * c);
}

void image_to_marker(double cx, double cy, double heading, double radius, double x, double y,
                     double& u, double& v) {
  double c = std::cos(heading), s = std::sin(heading);
  double dx = (x - cx) / radius, dy = (y - cy) / radius;
  u = dx * c + dy * s;
  v = -dx * s + dy * c;
}

bool marker_point_is_deep(double u, double v, int id, double margin) {
  MarkerPart p = marker_part_at(u, v, id);
  // Neighbouring cells of equal colour count as one part for this purpose.
  auto same = [&](MarkerPart q) {
    auto cls = [](MarkerPart x) {
      return x == MarkerPart::CellWhite ? MarkerPart::Disc
             : x == MarkerPart::CellBlack ? MarkerPart::Pentagon : x;
    };
    return cls(q) == cls(p);
  };
  // A ring of 16 points plus a half-way ring: every part is at least 0.2 R
  // across, so with margins below that nothing thinner can hide between.
  for (int k = 0; k < 16; ++k) {
    double a = 2.0 * M_PI * k / 16.0;
    for (double f : {0.5, 1.0})
      if (!same(marker_part_at(u + f * margin * std::cos(a), v + f * margin * std::sin(a), id)))
        return false;
  }
  return true;
}

}  // namespace mrt::render

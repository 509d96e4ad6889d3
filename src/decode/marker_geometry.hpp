// The marker of shared/MARKER.md in marker-frame units of R (origin at the
// ring centre, +x forward, +y to the robot's right).
#ifndef MRT_DECODE_MARKER_GEOMETRY_HPP
#define MRT_DECODE_MARKER_GEOMETRY_HPP

#include <cmath>

namespace mrt {
namespace decode {
namespace marker {

constexpr double kRingInner = 0.84;
constexpr double kRingOuter = 1.00;

constexpr int kPentagonVertices = 5;
constexpr double kPentagon[kPentagonVertices][2] = {
    {0.74, 0.0}, {0.32, 0.46}, {0.0, 0.46}, {0.0, -0.46}, {0.32, -0.46}};

// Edge i (vertex i to i + 1) as an outward unit normal (nx, ny) and offset:
// n . p - offset is the signed distance of p to the edge's line, > 0 outside.
inline void pentagon_edge(int i, double& nx, double& ny, double& offset) {
  const double* a = kPentagon[i];
  const double* b = kPentagon[(i + 1) % kPentagonVertices];
  nx = b[1] - a[1];
  ny = -(b[0] - a[0]);
  const double len = std::sqrt(nx * nx + ny * ny);
  nx /= len;
  ny /= len;
  offset = nx * a[0] + ny * a[1];
  // The point (0.3, 0) is inside: flip the normal if it says otherwise.
  if (nx * 0.3 - offset > 0) {
    nx = -nx;
    ny = -ny;
    offset = -offset;
  }
}

// The pentagon is symmetric about the marker's x axis, so in the marker
// frame (u, w) its signed distance is the max of three terms: the back edge
// -u, the top/bottom edges |w| - half_y and the two slanted edges
// (sx, sy) . (u, |w|) - soff. In the precision of the loop that uses it
// (the template's double sums, the barcode reader's float basis).
template <class T>
struct PentagonTerms {
  T sx, sy, soff;  // slanted edge, sy >= 0
  T half_y;        // top/bottom edge offset (0.46)
  PentagonTerms() {
    double nx, ny, off;
    pentagon_edge(0, nx, ny, off);
    sx = static_cast<T>(nx);
    sy = static_cast<T>(std::abs(ny));
    soff = static_cast<T>(off);
    half_y = static_cast<T>(kPentagon[1][1]);
  }
};

constexpr double kCellSide = 0.20;
constexpr int kCells = 6;
// Centre of barcode cell b = 3 * row + column.
inline double cell_centre_x(int bit) { return -0.16 - kCellSide * ((bit % 3) + 0.5); }
inline double cell_centre_y(int bit) { return kCellSide * ((bit / 3) - 0.5); }

// The barcode block: x in [-0.76, -0.16], y in [-0.20, 0.20].
constexpr double kBarcodeX0 = -0.76, kBarcodeX1 = -0.16, kBarcodeHalfY = 0.20;

}  // namespace marker
}  // namespace decode
}  // namespace mrt

#endif

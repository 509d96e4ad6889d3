#include "decode/barcode_reader.hpp"

#include <algorithm>
#include <cmath>

#include "decode/marker_geometry.hpp"

namespace mrt {
namespace decode {

namespace {

// Signed distance (px, > 0 outside) to the pentagon, exact inside and a
// lower bound outside: enough to pick pixels well inside or well outside.
double pentagon_distance(double u, double w, double radius) {
  double sd = -1e9;
  for (int i = 0; i < marker::kPentagonVertices; ++i) {
    double nx, ny, off;
    marker::pentagon_edge(i, nx, ny, off);
    sd = std::max(sd, nx * u + ny * w - off * radius);
  }
  return sd;
}

}  // namespace

BarcodeRead read_barcode(const cv::Mat& raw, const DiscPixels& px, double radius, double cx,
                         double cy, double heading) {
  BarcodeRead out;
  if (px.value.empty() || raw.empty() || !(radius > 1)) return out;
  const double c = std::cos(heading), s = std::sin(heading);

  // Local levels: the pentagon's core is known black; the disc between the
  // pentagon, the barcode block and the ring is known white. Margins of
  // ~1 px keep blurred edges out of both.
  const double edge = 1.0;
  double bsum = 0, wsum = 0;
  int bn = 0, wn = 0;
  const double white_r2 = (0.74 * radius) * (0.74 * radius);
  for (size_t i = 0; i < px.value.size(); ++i) {
    const double u = px.dx[i] * c + px.dy[i] * s, w = -px.dx[i] * s + px.dy[i] * c;
    const double sd = pentagon_distance(u, w, radius);
    if (sd < -edge) {
      bsum += px.value[i];
      ++bn;
      continue;
    }
    if (sd < edge || px.dx[i] * px.dx[i] + px.dy[i] * px.dy[i] > white_r2) continue;
    const bool near_barcode = u > marker::kBarcodeX0 * radius - edge &&
                              u < marker::kBarcodeX1 * radius + edge &&
                              std::abs(w) < marker::kBarcodeHalfY * radius + edge;
    if (near_barcode) continue;
    wsum += px.value[i];
    ++wn;
  }
  if (bn < 3 || wn < 6) return out;
  out.black = bsum / bn;
  out.white = wsum / wn;
  const double span = out.white - out.black;
  if (!(span > 10)) return out;

  // Each cell: a 3 x 3 bilinear grid over its inner ~half, where the
  // neighbours' blur reaches least.
  const double q = 0.055 * radius;
  out.id = 0;
  out.margin = 0.5;
  for (int bit = 0; bit < marker::kCells; ++bit) {
    const double u0 = marker::cell_centre_x(bit) * radius, w0 = marker::cell_centre_y(bit) * radius;
    double sum = 0;
    for (int j = -1; j <= 1; ++j) {
      for (int i = -1; i <= 1; ++i) {
        const double u = u0 + i * q, w = w0 + j * q;
        sum += sample_raw(raw, cx + u * c - w * s, cy + u * s + w * c);
      }
    }
    const double dark = (out.white - sum / 9) / span;
    out.darkness[bit] = dark;
    if (dark > 0.5) out.id |= 1 << bit;
    out.margin = std::min(out.margin, std::abs(dark - 0.5));
  }
  out.ok = true;
  return out;
}

}  // namespace decode
}  // namespace mrt

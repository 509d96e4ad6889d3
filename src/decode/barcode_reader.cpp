#include "decode/barcode_reader.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>

#include "decode/marker_geometry.hpp"

namespace mrt {
namespace decode {

namespace {

// Signed distance (px, > 0 outside) to the pentagon, exact inside and a
// lower bound outside: enough to pick pixels well inside or well outside.
struct Pentagon {
  double nx[marker::kPentagonVertices], ny[marker::kPentagonVertices], off[marker::kPentagonVertices];
  Pentagon() {
    for (int i = 0; i < marker::kPentagonVertices; ++i) marker::pentagon_edge(i, nx[i], ny[i], off[i]);
  }
  double distance(double u, double w, double radius) const {
    double sd = -1e9;
    for (int i = 0; i < marker::kPentagonVertices; ++i) sd = std::max(sd, nx[i] * u + ny[i] * w - off[i] * radius);
    return sd;
  }
};
const Pentagon kPentagonEdges;

// Blur of the cell model, px. Overestimating it only sharpens the fit
// (a little more noise); underestimating it lets blurred cells flip, so it
// sits at the blurry end of what cameras in focus give.
constexpr double kModelBlurPx = 0.9;

}  // namespace

MarkerLevels measure_levels(const DiscPixels& px, double radius, double heading) {
  MarkerLevels lv;
  if (px.count == 0 || !(radius > 1)) return lv;
  const double c = std::cos(heading), s = std::sin(heading);
  // Margins of ~1 px keep blurred edges out of both.
  const double edge = 1.0;
  double bsum = 0, wsum = 0;
  int bn = 0, wn = 0;
  const double white_r2 = (0.74 * radius) * (0.74 * radius);
  for (size_t i = 0; i < px.count; ++i) {
    const double u = px.dx[i] * c + px.dy[i] * s, w = -px.dx[i] * s + px.dy[i] * c;
    const double sd = kPentagonEdges.distance(u, w, radius);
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
  if (bn < 3 || wn < 6) return lv;
  lv.black = bsum / bn;
  lv.white = wsum / wn;
  lv.ok = true;
  return lv;
}

BarcodeRead read_barcode(const DiscPixels& px, double radius, double heading,
                         const MarkerLevels& levels) {
  BarcodeRead out;
  if (px.count == 0 || !(radius > 1) || !levels.ok) return out;
  const double c = std::cos(heading), s = std::sin(heading);
  out.black = levels.black;
  out.white = levels.white;
  const double span = out.white - out.black;
  if (!(span > 10)) return out;

  // Cells are only ~2.6 px wide at R = 13, so blur mixes neighbours: a
  // lone black cell among white ones may average below half darkness. So
  // the darkness of the barcode area is fitted as pentagon + sum of x_b *
  // (cell b blurred by a Gaussian), least squares over x, and x_b > 0.5 is
  // a black cell. Pixels near the ring are left out (in the raw mosaic the
  // red ring looks dark at green and blue sites).
  const double sigma = kModelBlurPx;
  // The Gaussian CDF as a smoothstep of the same slope at 0 (error < 0.02,
  // far below what the guessed blur costs; no transcendental calls).
  const double width = sigma * std::sqrt(2 * M_PI) * 1.5;
  const double inv_width = 1.0 / width;
  auto phi = [inv_width](double z) {
    const double t = std::clamp(z * inv_width + 0.5, 0.0, 1.0);
    return t * t * (3 - 2 * t);
  };
  const double u_edges[4] = {-0.16 * radius, -0.36 * radius, -0.56 * radius, -0.76 * radius};
  const double w_edges[3] = {-0.2 * radius, 0.0, 0.2 * radius};
  const double ulo = -0.82 * radius, uhi = -0.08 * radius, wmax = 0.28 * radius;
  const double r2max = (0.74 * radius) * (0.74 * radius);
  cv::Matx66d A = cv::Matx66d::zeros();
  cv::Vec6d rhs(0, 0, 0, 0, 0, 0);
  int used = 0;
  for (size_t i = 0; i < px.count; ++i) {
    const double dx = px.dx[i], dy = px.dy[i];
    if (dx * dx + dy * dy > r2max) continue;
    const double u = dx * c + dy * s, w = -dx * s + dy * c;
    if (u < ulo || u > uhi || std::abs(w) > wmax) continue;
    double eu[4], ew[3];
    for (int k = 0; k < 4; ++k) eu[k] = phi(u - u_edges[k]);
    for (int k = 0; k < 3; ++k) ew[k] = phi(w - w_edges[k]);
    double K[marker::kCells];
    for (int b = 0; b < marker::kCells; ++b) {
      const int col = b % 3, row = b / 3;
      K[b] = (eu[col + 1] - eu[col]) * (ew[row] - ew[row + 1]);
    }
    const double pent = phi(-kPentagonEdges.distance(u, w, radius));
    const double d = (out.white - px.value[i]) / span - pent;
    for (int p = 0; p < marker::kCells; ++p) {
      for (int q = 0; q < marker::kCells; ++q) A(p, q) += K[p] * K[q];
      rhs[p] += K[p] * d;
    }
    ++used;
  }
  if (used < 12) return out;
  // A weak pull towards "undecided" keeps cells with few pixels (frame
  // border) from blowing up.
  double trace = 0;
  for (int b = 0; b < marker::kCells; ++b) trace += A(b, b);
  const double lambda = 0.02 * trace / marker::kCells;
  for (int b = 0; b < marker::kCells; ++b) {
    A(b, b) += lambda;
    rhs[b] += 0.5 * lambda;
  }
  cv::Vec6d x;
  if (!cv::solve(A, rhs, x, cv::DECOMP_CHOLESKY)) return out;
  out.id = 0;
  out.margin = 0.5;
  for (int bit = 0; bit < marker::kCells; ++bit) {
    out.darkness[bit] = x[bit];
    if (x[bit] > 0.5) out.id |= 1 << bit;
    out.margin = std::min(out.margin, std::abs(x[bit] - 0.5));
  }
  out.ok = true;
  return out;
}

}  // namespace decode
}  // namespace mrt

#include "decode/occluder_mask.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "decode/marker_geometry.hpp"

namespace mrt {
namespace decode {

namespace {

// The pentagon's edges, once.
struct PentagonEdges {
  double nx[marker::kPentagonVertices], ny[marker::kPentagonVertices], off[marker::kPentagonVertices];
  PentagonEdges() {
    for (int i = 0; i < marker::kPentagonVertices; ++i) marker::pentagon_edge(i, nx[i], ny[i], off[i]);
  }
  // Signed distance in the marker frame (px), > 0 outside.
  double distance(double u, double w, double radius) const {
    double sd = -1e9;
    for (int i = 0; i < marker::kPentagonVertices; ++i) sd = std::max(sd, nx[i] * u + ny[i] * w - off[i] * radius);
    return sd;
  }
};
const PentagonEdges kPentagon;

// Distance outside the barcode block (px), <= 0 inside.
double block_distance(double u, double w, double radius) {
  const double du = std::max(marker::kBarcodeX0 * radius - u, u - marker::kBarcodeX1 * radius);
  const double dw = std::abs(w) - marker::kBarcodeHalfY * radius;
  return std::max(du, dw);
}

}  // namespace

OccluderMask mask_occluders(DiscPixels& px, double radius, double heading, double blur_px,
                            const std::vector<cv::Point2d>& ring_gaps) {
  OccluderMask out;
  const double span = px.white - px.black;
  if (px.count < 24 || !(span > 10) || !(radius > 1)) return out;
  const double c = std::cos(heading), s = std::sin(heading);
  // Margins keep the blurred edges of the marker's own parts out.
  const double margin = 0.5 + 1.2 * blur_px;
  const double rim = marker::kRingInner * radius - margin;
  const double dark_level = px.black + 0.45 * span, bright_level = px.black + 0.55 * span;
  static thread_local std::vector<int> dark;
  dark.clear();
  std::vector<int> bright;
  for (size_t i = 0; i < px.count; ++i) {
    if (px.weight[i] <= 0) continue;
    const double dx = px.dx[i], dy = px.dy[i];
    const double u = dx * c + dy * s, w = dy * c - dx * s;
    const double pd = kPentagon.distance(u, w, radius);
    if (pd < -margin && px.value[i] > bright_level && px.at_top[i] == 0) bright.push_back(static_cast<int>(i));
    if (pd < margin || block_distance(u, w, radius) < margin || dx * dx + dy * dy > rim * rim) continue;
    if (px.value[i] < dark_level) dark.push_back(static_cast<int>(i));
  }
  // Glints saturate (they are already left out as clipped where the fit is
  // not bright); what is bright in the pentagon's core and not clipped goes.
  out.bright = static_cast<int>(bright.size());
  for (int i : bright) {
    px.weight[i] = 0;
    ++out.masked;
  }
  out.dark = static_cast<int>(dark.size());
  // Dark pixels and ring gaps together: a cable shows in both, and a cable
  // along the barcode block shows mostly in the gaps.
  static thread_local std::vector<cv::Point2d> pts;
  pts.clear();
  for (int i : dark) pts.emplace_back(px.dx[i], px.dy[i]);
  for (const cv::Point2d& g : ring_gaps) pts.push_back(g);
  if (pts.size() < 3) return out;
  // The points' principal axis: a cable when they spread along it and
  // hardly across.
  double mx = 0, my = 0;
  for (const cv::Point2d& p : pts) {
    mx += p.x;
    my += p.y;
  }
  mx /= pts.size();
  my /= pts.size();
  double sxx = 0, sxy = 0, syy = 0;
  for (const cv::Point2d& p : pts) {
    const double ex = p.x - mx, ey = p.y - my;
    sxx += ex * ex;
    sxy += ex * ey;
    syy += ey * ey;
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);  // major axis
  const double nx = -std::sin(angle), ny = std::cos(angle);    // its normal
  const double offset = nx * mx + ny * my;
  double across = 0, along_lo = 1e9, along_hi = -1e9;
  for (const cv::Point2d& p : pts) {
    across = std::max(across, std::abs(nx * p.x + ny * p.y - offset));
    const double t = ny * p.x - nx * p.y;
    along_lo = std::min(along_lo, t);
    along_hi = std::max(along_hi, t);
  }
  // A line: long (over half of R) and thin (0.15 R either side, blur and
  // pixels aside), with dark pixels inside: ring gaps alone are also what
  // motion blur leaves along the direction of travel, or a neighbour.
  out.line = out.dark >= 3 && pts.size() >= 4 && along_hi - along_lo > 0.5 * radius &&
             across < 0.15 * radius + margin;
  if (!out.line) {
    for (int i : dark) {
      px.weight[i] = 0;
      ++out.masked;
    }
    return out;
  }
  out.line_nx = nx;
  out.line_ny = ny;
  out.line_offset = offset;
  out.half_width = across + margin;
  for (size_t i = 0; i < px.count; ++i) {
    if (px.weight[i] <= 0) continue;
    if (std::abs(nx * px.dx[i] + ny * px.dy[i] - offset) <= out.half_width) {
      px.weight[i] = 0;
      ++out.masked;
    }
  }
  return out;
}

int mask_glints(DiscPixels& px, const cv::Mat& raw, double halo) {
  if (px.clipped == 0 || px.white_clips || raw.empty()) return 0;
  // The clipped pixels' halo, on the crop.
  static thread_local cv::Mat near;
  near.create(raw.size(), CV_8UC1);
  near.setTo(0);
  const int reach = static_cast<int>(std::ceil(halo));
  const double halo2 = halo * halo;
  for (size_t i = 0; i < px.count; ++i) {
    if (px.at_top[i] == 0) continue;
    const int x = px.crop_index[i] % raw.cols, y = px.crop_index[i] / raw.cols;
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dx = -reach; dx <= reach; ++dx) {
        const int xx = x + dx, yy = y + dy;
        if (xx < 0 || yy < 0 || xx >= raw.cols || yy >= raw.rows || dx * dx + dy * dy > halo2) continue;
        near.at<uint8_t>(yy, xx) = 1;
      }
  }
  int masked = 0;
  for (size_t i = 0; i < px.count; ++i) {
    if (px.weight[i] <= 0 || !near.data[px.crop_index[i]]) continue;
    px.weight[i] = 0;
    ++masked;
  }
  return masked;
}

}  // namespace decode
}  // namespace mrt

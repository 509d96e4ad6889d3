#include "decode/ring_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

namespace mrt {
namespace decode {

namespace {

constexpr int kRays = 64;

struct EdgePoint {
  double x, y;  // relative to the fit origin
  int kind;     // 0 inner (rising) edge, 1 outer (falling) edge
  int ray;
  bool inlier;
};

struct Circle {
  double a = 0, b = 0;     // centre relative to the fit origin
  double r[2] = {0, 0};    // inner, outer radius
  bool has[2] = {false, false};
  bool ok = false;
};

struct RayTable {
  double dx[kRays], dy[kRays];
  RayTable() {
    for (int k = 0; k < kRays; ++k) {
      dx[k] = std::cos(2 * CV_PI * k / kRays);
      dy[k] = std::sin(2 * CV_PI * k / kRays);
    }
  }
};
const RayTable kRayDir;

inline float bilinear(const cv::Mat& img, double x, double y) {
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const float* r0 = img.ptr<float>(y0) + x0;
  const float* r1 = img.ptr<float>(y0 + 1) + x0;
  return (r0[0] * (1 - fx) + r0[1] * fx) * (1 - fy) + (r1[0] * (1 - fx) + r1[1] * fx) * fy;
}

double median_of(std::vector<double>& v) {
  if (v.empty()) return 0;
  const size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + m, v.end());
  return v[m];
}

// Concentric circles through the inlier points: an algebraic (Kasa) fit
// x^2 + y^2 = 2ax + 2by + c_k gives the start, a few Gauss-Newton steps on
// the geometric distances remove the Kasa bias on partly visible rings.
Circle fit_concentric(const std::vector<EdgePoint>& pts, int gauss_newton_steps) {
  Circle c;
  int n[2] = {0, 0};
  for (const EdgePoint& p : pts)
    if (p.inlier) ++n[p.kind];
  if (n[0] + n[1] < 6) return c;
  c.has[0] = n[0] >= 3;
  c.has[1] = n[1] >= 3;
  if (!c.has[0] && !c.has[1]) return c;

  cv::Matx44d A = cv::Matx44d::zeros();
  cv::Vec4d rhs(0, 0, 0, 0);
  for (const EdgePoint& p : pts) {
    if (!p.inlier || !c.has[p.kind]) continue;
    const double row[4] = {2 * p.x, 2 * p.y, p.kind == 0 ? 1.0 : 0.0, p.kind == 1 ? 1.0 : 0.0};
    const double z = p.x * p.x + p.y * p.y;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) A(i, j) += row[i] * row[j];
      rhs[i] += row[i] * z;
    }
  }
  for (int k = 0; k < 2; ++k)
    if (!c.has[k]) A(2 + k, 2 + k) = 1;  // unused radius: keep the system regular
  cv::Vec4d sol;
  if (!cv::solve(A, rhs, sol, cv::DECOMP_LU)) return c;
  c.a = sol[0];
  c.b = sol[1];
  for (int k = 0; k < 2; ++k) {
    const double r2 = sol[2 + k] + c.a * c.a + c.b * c.b;
    c.r[k] = r2 > 0 ? std::sqrt(r2) : 0;
  }

  for (int it = 0; it < gauss_newton_steps; ++it) {
    cv::Matx44d J = cv::Matx44d::zeros();
    cv::Vec4d g(0, 0, 0, 0);
    for (const EdgePoint& p : pts) {
      if (!p.inlier || !c.has[p.kind]) continue;
      const double dx = p.x - c.a, dy = p.y - c.b;
      const double d = std::sqrt(dx * dx + dy * dy);
      if (d < 1e-9) continue;
      const double res = d - c.r[p.kind];
      const double row[4] = {-dx / d, -dy / d, p.kind == 0 ? -1.0 : 0.0, p.kind == 1 ? -1.0 : 0.0};
      for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) J(i, j) += row[i] * row[j];
        g[i] += row[i] * res;
      }
    }
    for (int k = 0; k < 2; ++k)
      if (!c.has[k]) J(2 + k, 2 + k) = 1;
    cv::Vec4d delta;
    if (!cv::solve(J, -g, delta, cv::DECOMP_LU)) break;
    c.a += delta[0];
    c.b += delta[1];
    c.r[0] += delta[2];
    c.r[1] += delta[3];
    if (std::abs(delta[0]) + std::abs(delta[1]) < 1e-4) break;
  }
  c.ok = std::isfinite(c.a) && std::isfinite(c.b);
  return c;
}

double residual_of(const EdgePoint& p, const Circle& c) {
  return std::sqrt((p.x - c.a) * (p.x - c.a) + (p.y - c.b) * (p.y - c.b)) - c.r[p.kind];
}

struct Pass {
  std::vector<EdgePoint> pts;
  Circle circle;
  double level = 0;
  int visible = 0;
};

// Rays (every `ray_step`-th of kRays) from (ox, oy) between radii rmin and
// rmax, sampled every `step` px: on each, the first run of
// ringness above half the ring level is this ring (the origin lies inside
// the white disc, so a neighbour's ring or a distractor can only come after
// it); its rising and falling half-level crossings are the edge points.
Pass cast_rays(const cv::Mat& img, const cv::Rect& valid, double radius, double ox, double oy,
               double rmin, double rmax, int ray_step, double step) {
  Pass pass;
  const int samples = std::max(4, static_cast<int>((rmax - rmin) / step) + 1);
  static thread_local std::vector<float> prof;
  prof.resize(static_cast<size_t>(kRays) * samples);
  std::array<int, kRays> len{};
  static thread_local std::vector<double> maxima;
  maxima.clear();
  // Bilinear sampling reads (x+1, y+1): keep one pixel inside `valid`.
  const double xlo = valid.x, ylo = valid.y;
  const double xhi = valid.x + valid.width - 1.001, yhi = valid.y + valid.height - 1.001;
  for (int k = 0; k < kRays; k += ray_step) {
    const double dx = kRayDir.dx[k], dy = kRayDir.dy[k];
    float* p = &prof[static_cast<size_t>(k) * samples];
    float mx = -1e9f;
    int j = 0;
    for (; j < samples; ++j) {
      const double r = rmin + j * step;
      const double x = ox + r * dx, y = oy + r * dy;
      if (!(x >= xlo && y >= ylo && x < xhi && y < yhi)) break;
      p[j] = bilinear(img, x, y);
      mx = std::max(mx, p[j]);
    }
    len[k] = j;
    if (j == samples) maxima.push_back(mx);
  }
  if (maxima.size() < static_cast<size_t>(kRays / 4 / ray_step)) {
    for (int k = 0; k < kRays; k += ray_step)
      if (len[k] > 0) maxima.push_back(*std::max_element(&prof[k * samples], &prof[k * samples] + len[k]));
  }
  pass.level = median_of(maxima);
  if (!(pass.level > 0)) return pass;
  const float half = static_cast<float>(0.5 * pass.level);
  const double max_width = 0.42 * radius;

  for (int k = 0; k < kRays; k += ray_step) {
    const float* p = &prof[static_cast<size_t>(k) * samples];
    const int n = len[k];
    if (n == samples) ++pass.visible;
    if (n < 2 || p[0] >= half) continue;
    int j = 1;
    while (j < n && p[j] < half) ++j;
    if (j >= n) continue;
    if (n < samples) ++pass.visible;  // cut by the frame border, but after the ring began
    const double dx = kRayDir.dx[k], dy = kRayDir.dy[k];
    const double r_in = rmin + (j - 1 + (half - p[j - 1]) / (p[j] - p[j - 1])) * step;
    pass.pts.push_back({ox + r_in * dx, oy + r_in * dy, 0, k, true});
    int m = j + 1;
    while (m < n && p[m] >= half) ++m;
    if (m >= n) continue;
    const double r_out = rmin + (m - 1 + (p[m - 1] - half) / (p[m - 1] - p[m])) * step;
    // A touching neighbour's ring or a distractor fused to this ring
    // makes the run too wide: its outer edge is not ours.
    if (r_out - r_in <= max_width) pass.pts.push_back({ox + r_out * dx, oy + r_out * dy, 1, k, true});
  }
  return pass;
}

// Fits concentric circles with iterative outlier rejection (a neighbour's
// ring, a distractor or demosaic fringes spoil some rays).
void robust_fit(Pass& pass, double radius, double ox, double oy, int max_rounds) {
  for (EdgePoint& p : pass.pts) {
    p.x -= ox;
    p.y -= oy;
  }
  // Algebraic fits while the inliers settle, geometric steps once they have.
  for (int it = 0; it < max_rounds; ++it) {
    Circle c = fit_concentric(pass.pts, 0);
    if (!c.ok) {
      pass.circle = c;
      break;
    }
    pass.circle = c;
    static thread_local std::vector<double> abs_res;
    abs_res.clear();
    for (const EdgePoint& p : pass.pts)
      if (p.inlier && c.has[p.kind]) abs_res.push_back(std::abs(residual_of(p, c)));
    const double sigma = 1.4826 * median_of(abs_res);
    // The floor keeps sub-pixel noise from thinning the inliers; the cap
    // keeps a neighbour's ring (>= 0.16 R away) out even on a poor first fit.
    const double thr = std::clamp(3.0 * sigma, 0.35, std::max(0.35, 0.12 * radius));
    bool changed = false;
    for (EdgePoint& p : pass.pts) {
      const bool in = c.has[p.kind] && std::abs(residual_of(p, c)) < thr;
      changed |= in != p.inlier;
      p.inlier = in;
    }
    if (!changed) break;
  }
  if (pass.circle.ok) {
    const Circle c = fit_concentric(pass.pts, 2);
    if (c.ok) pass.circle = c;
  }
  pass.circle.a += ox;
  pass.circle.b += oy;
  for (EdgePoint& p : pass.pts) {
    p.x += ox;
    p.y += oy;
  }
}

}  // namespace

void ringness_image(const cv::Mat& bgr, int color, cv::Mat& out) {
  // Saturating 8-bit arithmetic: negative ringness (the other colours) is
  // as good as 0 for finding the ring, and OpenCV vectorises all of it.
  static thread_local cv::Mat planes[3], others, diff;
  cv::split(bgr, planes);
  const int ring = color == 1 ? 0 : 2;  // B or R plane
  cv::max(planes[1], planes[color == 1 ? 2 : 0], others);
  cv::subtract(planes[ring], others, diff);
  diff.convertTo(out, CV_32F);
}

RingFit fit_ring(const cv::Mat& ringness, const cv::Rect& valid, double radius, double cx,
                 double cy) {
  RingFit fit;
  fit.rays_total = kRays;
  if (ringness.empty() || ringness.type() != CV_32F || !(radius > 1) || !std::isfinite(cx) ||
      !std::isfinite(cy))
    return fit;
  const cv::Rect inside = valid & cv::Rect(0, 0, ringness.cols, ringness.rows);
  if (inside.width < 4 || inside.height < 4) return fit;

  // Wide first pass: the coarse centre may be ~0.4 R off.
  Pass pass = cast_rays(ringness, inside, radius, cx, cy, 0.3 * radius, 1.8 * radius, 2, 0.8);
  robust_fit(pass, radius, cx, cy, 3);
  if (!pass.circle.ok) return fit;
  // Narrow passes from the fitted centre: rays now cross the ring at right
  // angles and see less of any neighbour.
  for (int it = 0; it < 2; ++it) {
    const double ox = pass.circle.a, oy = pass.circle.b;
    if (std::hypot(ox - cx, oy - cy) > 1.2 * radius) return fit;
    Pass next = cast_rays(ringness, inside, radius, ox, oy, 0.6 * radius, 1.35 * radius, 1, 0.5);
    robust_fit(next, radius, ox, oy, 5);
    if (!next.circle.ok) return fit;
    pass = std::move(next);
    // Rays need not start exactly at the centre: edge points lie on the
    // circle from any origin inside it, so a small shift needs no new pass.
    if (std::hypot(pass.circle.a - ox, pass.circle.b - oy) < 0.3) break;
  }

  const Circle& c = pass.circle;
  fit.cx = c.a;
  fit.cy = c.b;
  fit.r_inner = c.has[0] ? c.r[0] : 0;
  fit.r_outer = c.has[1] ? c.r[1] : 0;
  fit.level = pass.level;
  fit.rays_visible = pass.visible;
  double ss = 0;
  int n = 0;
  std::array<bool, kRays> good{};
  for (const EdgePoint& p : pass.pts) {
    if (!p.inlier) continue;
    const double r = residual_of(p, c);
    ss += r * r;
    ++n;
    if (p.kind == 0) good[p.ray] = true;
  }
  fit.residual = n ? std::sqrt(ss / n) : 0;
  fit.rays_good = static_cast<int>(std::count(good.begin(), good.end(), true));

  // Ringness well inside the disc: ~0 for a marker, high for a solid red disc.
  double sum = 0;
  int cnt = 0;
  const double rin2 = 0.6 * radius * 0.6 * radius;
  for (int y = std::max(inside.y, static_cast<int>(c.b - 0.6 * radius));
       y <= std::min(inside.y + inside.height - 1, static_cast<int>(c.b + 0.6 * radius) + 1); ++y) {
    const float* row = ringness.ptr<float>(y);
    for (int x = std::max(inside.x, static_cast<int>(c.a - 0.6 * radius));
         x <= std::min(inside.x + inside.width - 1, static_cast<int>(c.a + 0.6 * radius) + 1); ++x) {
      if ((x - c.a) * (x - c.a) + (y - c.b) * (y - c.b) > rin2) continue;
      sum += std::max(0.0f, row[x]);
      ++cnt;
    }
  }
  fit.interior = cnt && pass.level > 0 ? sum / cnt / pass.level : 1;
  fit.ok = c.has[0] && fit.rays_good >= 3;
  return fit;
}

}  // namespace decode
}  // namespace mrt

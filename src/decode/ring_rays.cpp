#include "decode/ring_rays.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "decode/simd_loops.hpp"
#include "decode/thread_buffers.hpp"

namespace mrt {
namespace decode {

constexpr double kPi = 3.14159265358979323846;

namespace {

RayDirections make_ray_directions() {
  RayDirections d;
  for (int k = 0; k < kRingRays; ++k) {
    d.dx[k] = std::cos(2 * kPi * k / kRingRays);
    d.dy[k] = std::sin(2 * kPi * k / kRingRays);
  }
  return d;
}
const RayDirections& kRayDir = kRayDirections;

// One ray's samples: x0 + j sx, y0 + j sy, of which the first `used` are
// the ray's (the others pad it to whole SIMD steps).
struct RayLine {
  float x0 = 0, y0 = 0, sx = 0, sy = 0;
  int used = 0;
};

// Bilinear samples of `rays` rays, `count` each (a whole number of SIMD
// steps, so no sample runs alone), from ringness_from_mosaic's
// neighbourhoods, clamped to [0, x_max] x [0, y_max] (the caller keeps the
// samples it uses inside): ray r's at prof + r * count, and the maximum of
// its used samples at peaks[r] (0 for none; ringness is >= 0), the ray's
// peak for the ring's typical level. One call for all rays: a call per ray
// costs a third of its samples.
MRT_SIMD_CLONES void sample_rays(const uint32_t* __restrict quads, int stride, float x_max, float y_max,
                                 const RayLine* __restrict lines, int rays, int count, float* __restrict prof,
                                 float* __restrict peaks) {
  for (int r = 0; r < rays; ++r) {
    const RayLine line = lines[r];
    float* out = prof + static_cast<ptrdiff_t>(r) * count;
    const int samples = line.used > 0 ? count : 0;
    float peak = 0;
#pragma omp simd reduction(max : peak)
    for (int j = 0; j < samples; ++j) {
      const float x = vclamp(line.x0 + static_cast<float>(j) * line.sx, 0.0f, x_max);
      const float y = vclamp(line.y0 + static_cast<float>(j) * line.sy, 0.0f, y_max);
      const int ix = static_cast<int>(x), iy = static_cast<int>(y);
      const float fx = x - static_cast<float>(ix), fy = y - static_cast<float>(iy);
      const uint32_t q = quads[iy * stride + ix];
      const float a = static_cast<float>(q & 0xFF), b = static_cast<float>((q >> 8) & 0xFF);
      const float c = static_cast<float>((q >> 16) & 0xFF), d = static_cast<float>(q >> 24);
      const float top = a + (b - a) * fx, bottom = c + (d - c) * fx;
      const float v = top + (bottom - top) * fy;
      out[j] = v;
      // 1 for the samples used, 0 after: arithmetic, not a comparison,
      // which GCC would split the loop at (into loops of any length, with
      // tails).
      const float counts = static_cast<float>(((j - line.used) >> 31) & 1);
      peak = vmax(peak, v * counts);
    }
    peaks[r] = peak;
  }
}

// Samples per ray come in multiples of this (AVX2: 8 floats).
constexpr int kSampleStep = 8;

double median_of(std::vector<double>& v) {
  if (v.empty()) return 0;
  const size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + m, v.end());
  return v[m];
}

// The run of one ray's profile that is this ring: the first run above
// `weak` whose peak reaches `strong`, else the highest run above `weak`
// (runs start at sample 1 or later). Returns the peak's index (the first
// of equal ones), or -1.
int ring_run_peak(const float* p, int n, float weak, float strong) {
  // The first strong sample is in the run wanted (no earlier run reaches
  // `strong`): its run's ends, and the run's peak.
  int first_strong = 1;
  while (first_strong < n && p[first_strong] < strong) ++first_strong;
  if (first_strong < n) {
    int begin = first_strong;
    while (begin > 1 && p[begin - 1] >= weak) --begin;
    int peak = begin;
    for (int j = begin + 1; j < n && p[j] >= weak; ++j)
      if (p[j] > p[peak]) peak = j;
    return peak;
  }
  // No run reaches `strong`: the highest sample above `weak`.
  int best = -1;
  for (int j = 1; j < n; ++j)
    if (p[j] >= weak && (best < 0 || p[j] > p[best])) best = j;
  return best;
}

// cast_rays' profiles and the complete rays' peaks.
struct RayBuffers {
  std::vector<float> prof;
  std::vector<double> maxima;
};

}  // namespace

// Filled at start-up (nothing walks the rays during static initialisation).
extern const RayDirections kRayDirections = make_ray_directions();

void cast_rays(const Image& img, const Rect& valid, const RaySpan& span, RayScan& out) {
  out.origin_x = span.origin_x;
  out.origin_y = span.origin_y;
  out.level = 0;
  out.visible = 0;
  out.rays = 0;
  out.points.clear();
  out.points.reserve(2 * kRingRays);
  for (RayCrossing& c : out.crossing) c = RayCrossing{};
  std::fill(out.complete, out.complete + kRingRays, false);
  const int samples = std::max(4, static_cast<int>((span.r_last - span.r_first) / span.step) + 1);
  const int padded = (samples + kSampleStep - 1) / kSampleStep * kSampleStep;
  const int ray_step = std::max(1, span.ray_step);
  RayBuffers& buffers = thread_buffers<RayBuffers>();
  std::vector<float>& prof = buffers.prof;  // ray-major: ray k / ray_step, then sample
  prof.resize(static_cast<size_t>(kRingRays / ray_step + 1) * padded);
  int len[kRingRays] = {};
  RayLine lines[kRingRays];
  float peak[kRingRays];
  // Bilinear sampling reads (x + 1, y + 1): keep one pixel inside `valid`.
  const double xlo = valid.x, ylo = valid.y;
  const double xhi = valid.x + valid.width - 1.001, yhi = valid.y + valid.height - 1.001;
  const uint32_t* quads = img.ptr<uint32_t>(0);
  const int stride = static_cast<int>(img.step / sizeof(uint32_t));
  // Where a sample's neighbourhood stays in the image (the padding's).
  const float x_max = static_cast<float>(img.cols - 1), y_max = static_cast<float>(img.rows - 1);
  std::vector<double>& maxima = buffers.maxima;
  maxima.clear();
  // Every sample of every ray is inside when the disc they span is (with a
  // margin far above the rounding of their positions): no ray needs its
  // length found.
  const double reach = std::max(std::abs(span.r_first), std::abs(span.r_first + (samples - 1) * span.step)) + 1e-6;
  const bool all_inside = span.origin_x - reach >= xlo && span.origin_y - reach >= ylo &&
                          span.origin_x + reach < xhi && span.origin_y + reach < yhi;
  for (int k = 0; k < kRingRays; k += ray_step) {
    ++out.rays;
    const double dx = kRayDir.dx[k], dy = kRayDir.dy[k];
    const double x0 = span.origin_x + span.r_first * dx, y0 = span.origin_y + span.r_first * dy;
    const double sx = span.step * dx, sy = span.step * dy;
    // The samples lie on a segment, so the ones inside the (convex) box are
    // a prefix: from the first that leaves it on, the ray has ended. Its
    // length from where the segment crosses the box's sides, nudged until
    // the exact test agrees.
    auto inside = [&](int j) {
      const double x = x0 + j * sx, y = y0 + j * sy;
      return x >= xlo && y >= ylo && x < xhi && y < yhi;
    };
    int n = 0;
    if (all_inside) {
      n = samples;
    } else if (inside(0)) {
      double last = samples - 1;
      if (sx > 0) last = std::min(last, (xhi - x0) / sx);
      if (sx < 0) last = std::min(last, (xlo - x0) / sx);
      if (sy > 0) last = std::min(last, (yhi - y0) / sy);
      if (sy < 0) last = std::min(last, (ylo - y0) / sy);
      n = std::min(samples, static_cast<int>(last) + 1);
      while (n > 1 && !inside(n - 1)) --n;
      while (n < samples && inside(n)) ++n;
    }
    len[k] = n;
    out.complete[k] = n == samples;
    lines[k / ray_step] = {static_cast<float>(x0), static_cast<float>(y0), static_cast<float>(sx),
                           static_cast<float>(sy), n};
  }
  sample_rays(quads, stride, x_max, y_max, lines, out.rays, padded, prof.data(), peak);
  for (int k = 0; k < kRingRays; k += ray_step)
    if (len[k] == samples) maxima.push_back(peak[k / ray_step]);
  if (maxima.size() < static_cast<size_t>(out.rays / 4)) {
    maxima.clear();
    for (int k = 0; k < kRingRays; k += ray_step)
      if (len[k] > 0) maxima.push_back(peak[k / ray_step]);
  }
  out.level = median_of(maxima);
  if (!(out.level > 0)) return;
  // A ray's ring run must reach 30 % of the typical level, and the first
  // one reaching half of it is ours. Its edges lie at half the typical
  // level, or at half its own peak where that is lower, so that a ring
  // dimmed on one side (motion blur, a cable's shadow) keeps them; the
  // typical level is the steadier of the two where both serve.
  const float weak = static_cast<float>(0.3 * out.level), strong = static_cast<float>(0.5 * out.level);
  for (int k = 0; k < kRingRays; k += ray_step) {
    const float* p = &prof[static_cast<size_t>(k / ray_step) * padded];
    const int n = len[k];
    if (n == samples) ++out.visible;
    if (n < 2 || p[0] >= strong) continue;
    const int jp = ring_run_peak(p, n, weak, strong);
    if (jp < 1) continue;
    const float half = 0.5f * vmin(p[jp], static_cast<float>(out.level));
    int j = jp;
    while (j >= 1 && p[j - 1] >= half) --j;
    if (j < 1) continue;
    if (n < samples) ++out.visible;  // cut by the crop border, but after the ring began
    const double dx = kRayDir.dx[k], dy = kRayDir.dy[k];
    RayCrossing& c = out.crossing[k];
    c.found = true;
    c.peak = p[jp];
    c.r_inner = span.r_first + (j - 1 + (half - p[j - 1]) / (p[j] - p[j - 1])) * span.step;
    out.points.push_back({span.origin_x + c.r_inner * dx, span.origin_y + c.r_inner * dy, EdgeKind::Inner, k, true});
    int m = jp + 1;
    while (m < n && p[m] >= half) ++m;
    if (m >= n) continue;
    const double r_out = span.r_first + (m - 1 + (p[m - 1] - half) / (p[m - 1] - p[m])) * span.step;
    // A touching neighbour's ring or a distractor fused to this ring makes
    // the run too wide: its outer edge is not ours.
    if (r_out - c.r_inner > span.max_run_width) continue;
    c.r_outer = r_out;
    out.points.push_back({span.origin_x + r_out * dx, span.origin_y + r_out * dy, EdgeKind::Outer, k, true});
  }
}

}  // namespace decode
}  // namespace mrt

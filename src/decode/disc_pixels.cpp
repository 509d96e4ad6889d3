#include "decode/disc_pixels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace mrt {
namespace decode {

namespace {

// The k-th smallest value of an 8-bit histogram.
float kth_value(const int* hist, size_t k) {
  size_t cum = 0;
  for (int b = 0; b < 256; ++b) {
    cum += static_cast<size_t>(hist[b]);
    if (cum > k) return static_cast<float>(b);
  }
  return 255.0f;
}

// Percentiles of the black and white levels: 10 % lies in the pentagon's
// core, 85 % in the white disc.
constexpr double kBlackShare = 0.10, kWhiteShare = 0.85;

// The white clips when its percentile reaches this (within 20 levels of
// the top: lit a little more somewhere on the disc, it clips there), or
// when one site clips over this share of its pixels.
constexpr double kClippedWhite = 235, kClippedSiteShare = 0.3;

// Resized to `n` real entries plus zeros up to `padded` (only the padding
// is written here: the caller fills every real entry).
template <typename T>
void size_padded(std::vector<T>& v, size_t n, size_t padded) {
  v.resize(padded);
  std::fill(v.begin() + static_cast<std::ptrdiff_t>(n), v.end(), T{});
}

}  // namespace

void subsample(const DiscPixels& in, int step, DiscPixels& out) {
  // Sized once and filled by index (a push_back per entry of seven vectors
  // cost more than the copies).
  const size_t stride = static_cast<size_t>(std::max(step, 1));
  const size_t n = in.count ? (in.count - 1) / stride + 1 : 0;
  const size_t padded = (n + kPad - 1) / kPad * kPad;
  size_padded(out.dx, n, padded);
  size_padded(out.dy, n, padded);
  size_padded(out.value, n, padded);
  size_padded(out.weight, n, padded);
  size_padded(out.site, n, padded);
  size_padded(out.at_top, n, padded);
  size_padded(out.crop_index, n, padded);
  for (size_t j = 0, i = 0; j < n; ++j, i += stride) {
    out.site[j] = in.site[i];
    out.at_top[j] = in.at_top[i];
    out.crop_index[j] = in.crop_index[i];
    out.dx[j] = in.dx[i];
    out.dy[j] = in.dy[i];
    out.value[j] = in.value[i];
    out.weight[j] = 1.0f;
  }
  out.count = n;
  out.black = in.black;
  out.white = in.white;
  out.clipped = in.clipped;
}

size_t DiscPixels::within(double r) const {
  if (bucket_end.empty() || !(r > 0)) return 0;
  const size_t b = std::min(bucket_end.size() - 1, static_cast<size_t>(std::ceil(r * kBucketsPerPx)) - 1);
  return bucket_end[b];
}

void collect_disc_pixels(const Image& raw, const Rect& valid, const MarkerFrame& f, double max_r,
                         double core_r, DiscPixels& out) {
  out.dx.clear();
  out.dy.clear();
  out.value.clear();
  out.weight.clear();
  out.site.clear();
  out.at_top.clear();
  out.crop_index.clear();
  out.bucket_end.clear();
  out.count = 0;
  out.black = out.white = 0;
  out.clipped = 0;
  out.white_clips = false;
  out.noise = 0;
  const Rect box = valid & Rect(0, 0, raw.cols, raw.rows);
  if (box.empty() || !std::isfinite(f.cx) || !std::isfinite(f.cy) || !(max_r > 0)) return;
  // The disc is an ellipse in the image: its half-extent is max_r over the
  // smaller of the map's two scales.
  const double smaller = std::min(f.m00 + f.m11 - std::hypot(f.m00 - f.m11, 2 * f.m01),
                                  f.m00 + f.m11 + std::hypot(f.m00 - f.m11, 2 * f.m01)) * 0.5;
  const double reach = max_r / std::max(smaller, 0.25);
  const int y0 = std::max(box.y, static_cast<int>(std::floor(f.cy - reach)));
  const int y1 = std::min(box.y + box.height - 1, static_cast<int>(std::ceil(f.cy + reach)));
  const int x0 = std::max(box.x, static_cast<int>(std::floor(f.cx - reach)));
  const int x1 = std::min(box.x + box.width - 1, static_cast<int>(std::ceil(f.cx + reach)));
  if (y1 < y0 || x1 < x0) return;
  const double r2 = max_r * max_r, core2 = core_r * core_r;
  const size_t cap = static_cast<size_t>(y1 - y0 + 1) * static_cast<size_t>(x1 - x0 + 1);
  // Gathered in scan order, then put in order of their radius (buckets of
  // 1 / kBucketsPerPx px), so that "the pixels within r" is a prefix.
  struct Gathered {
    float u, v, value, site;
    int bucket, crop_index;
  };
  static thread_local std::vector<Gathered> g;
  g.resize(cap);
  const int buckets = static_cast<int>(std::ceil(max_r * kBucketsPerPx)) + 1;
  out.bucket_end.assign(static_cast<size_t>(buckets), 0);
  // Each site's gain (a camera's white balance, its channels' response):
  // well inside the ring every site samples the same neutral marker, so
  // their means agree once their gains are divided out. Clipped whites make
  // a site's mean say nothing of its gain, so a core with any leaves all
  // gains at 1.
  // (Integer sums: exact, so the same in any order.)
  int64_t sum[4] = {0, 0, 0, 0};
  int num[4] = {0, 0, 0, 0}, core_clipped[4] = {0, 0, 0, 0}, clipped_at[4] = {0, 0, 0, 0}, at[4] = {0, 0, 0, 0};
  size_t n = 0;
  // |M (dx, dy)|^2 < r^2 is a quadratic in dx per row: each row's pixels
  // inside are one run, whose ends come from its roots (nudged until the
  // exact test agrees), so no pixel outside is visited.
  const double qa = f.m00 * f.m00 + f.m01 * f.m01;
  const double qb = f.m00 * f.m01 + f.m01 * f.m11;
  const double qc = f.m01 * f.m01 + f.m11 * f.m11;
  for (int y = y0; y <= y1; ++y) {
    const uint8_t* row = raw.ptr<uint8_t>(y);
    const double ddy = y - f.cy;
    const double b = qb * ddy, c = qc * ddy * ddy - r2, disc = b * b - qa * c;
    if (disc <= 0) continue;
    const double root = std::sqrt(disc);
    auto radius2 = [&](int x, double& u, double& v) {
      f.to_marker(x - f.cx, ddy, u, v);
      return u * u + v * v;
    };
    double u, v;
    int xa = std::max(x0, static_cast<int>(std::floor(f.cx + (-b - root) / qa)) - 1);
    int xb = std::min(x1, static_cast<int>(std::ceil(f.cx + (-b + root) / qa)) + 1);
    while (xa <= xb && radius2(xa, u, v) >= r2) ++xa;
    while (xb >= xa && radius2(xb, u, v) >= r2) --xb;
    const int row_site = (y & 1) << 1;
    if (xb >= xa) {
      // The run's pixels by column parity, counted at once.
      const int run = xb - xa + 1;
      at[row_site | (xa & 1)] += (run + 1) / 2;
      at[row_site | ((xa + 1) & 1)] += run / 2;
    }
    const int row_index = y * raw.cols;
    size_t* const bucket_end = out.bucket_end.data();
    for (int x = xa; x <= xb; ++x) {
      const double rr = radius2(x, u, v);
      const int s = row_site | (x & 1);
      const uint8_t value = row[x];
      Gathered& p = g[n++];
      p.u = static_cast<float>(u);
      p.v = static_cast<float>(v);
      p.value = value;
      p.site = static_cast<float>(s);
      p.crop_index = row_index + x;
      p.bucket = std::min(buckets - 1, static_cast<int>(std::sqrt(rr) * kBucketsPerPx));
      ++bucket_end[p.bucket];
      if (value >= 254) {
        // Clipped: rare (glints, overexposure).
        ++clipped_at[s];
        core_clipped[s] += rr < core2;
      } else if (rr < core2) {
        sum[s] += value;
        ++num[s];
      }
    }
  }
  if (n == 0) return;
  // Bucket counts to bucket ends, and the pixels scattered into order.
  size_t start = 0;
  for (size_t& e : out.bucket_end) {
    start += e;
    e = start;
  }
  static thread_local std::vector<size_t> next;
  next.resize(out.bucket_end.size());
  for (size_t b = 0; b < next.size(); ++b) next[b] = b ? out.bucket_end[b - 1] : 0;
  const size_t padded = (n + kPad - 1) / kPad * kPad;
  size_padded(out.dx, n, padded);
  size_padded(out.dy, n, padded);
  size_padded(out.value, n, padded);
  size_padded(out.site, n, padded);
  size_padded(out.at_top, n, padded);
  size_padded(out.weight, n, padded);
  size_padded(out.crop_index, n, padded);
  // A site that clips over a good part of the disc while others do not (a
  // channel's gain) says nothing reliable: its pixels are left out (weight
  // 0), and the other sites' gains come from their own means.
  bool dropped[4] = {false, false, false, false};
  int clipping_sites = 0;
  for (int s = 0; s < 4; ++s) clipping_sites += at[s] > 0 && clipped_at[s] > kClippedSiteShare * at[s];
  if (clipping_sites < 4)
    for (int s = 0; s < 4; ++s) dropped[s] = at[s] > 0 && clipped_at[s] > kClippedSiteShare * at[s];
  float gain[4] = {1, 1, 1, 1};
  int total = 0, any_clipped = 0;
  double all = 0;
  for (int s = 0; s < 4; ++s) {
    if (dropped[s]) continue;
    total += num[s];
    all += static_cast<double>(sum[s]);
    any_clipped += core_clipped[s];
  }
  // Clipped whites in the core make a site's mean say nothing of its gain.
  if (total >= 24 && all > 8.0 * total && any_clipped == 0) {
    const double mean = all / total;
    for (int s = 0; s < 4; ++s) {
      const double site_sum = static_cast<double>(sum[s]);
      if (!dropped[s] && num[s] >= 6 && site_sum > 8.0 * num[s]) gain[s] = static_cast<float>(mean * num[s] / site_sum);
    }
  }
  // Raw values are 8-bit: a histogram of the balanced ones gives the
  // percentiles to a level.
  int hist[256];
  std::memset(hist, 0, sizeof hist);
  size_t kept = 0;
  size_t* const next_at = next.data();
  float *const dx = out.dx.data(), *const dy = out.dy.data(), *const value = out.value.data();
  float *const site = out.site.data(), *const at_top = out.at_top.data(), *const weight = out.weight.data();
  int* const crop_index = out.crop_index.data();
  int clipped = 0;
  const bool any_dropped = dropped[0] || dropped[1] || dropped[2] || dropped[3];
  for (size_t i = 0; i < n; ++i) {
    const Gathered& p = g[i];
    const size_t at = next_at[p.bucket]++;
    const int s = static_cast<int>(p.site);
    const float balanced = p.value * gain[s];
    const bool top = p.value >= 254;
    dx[at] = p.u;
    dy[at] = p.v;
    value[at] = balanced;
    site[at] = p.site;
    at_top[at] = top ? 1.0f : 0.0f;
    crop_index[at] = p.crop_index;
    if (any_dropped && dropped[s]) {
      weight[at] = 0.0f;
      continue;
    }
    weight[at] = 1.0f;
    clipped += top;
    // (Balanced values are >= 0: only the top needs the clamp.)
    ++hist[std::min(static_cast<int>(balanced + 0.5f), 255)];
    ++kept;
  }
  out.clipped = clipped;
  out.count = n;
  if (kept < 8) return;
  out.black = kth_value(hist, static_cast<size_t>(kept * kBlackShare));
  out.white = kth_value(hist, static_cast<size_t>(kept * kWhiteShare));
  // The white clips when its percentile is near the top, or when every site
  // clips over a good part of the disc; a glint clips a few pixels only.
  out.white_clips = out.white >= kClippedWhite || clipping_sites == 4;
  // The sensor's noise, from differences of same-site neighbours two
  // pixels apart inside the disc's core: in the flat white and black most
  // of them are noise alone (sqrt 2 of it), so their median gives it
  // whatever edges there are. Clipped pairs differ by nothing whatever the
  // noise.
  int diffs[256] = {0};
  int m = 0;
  const int xa = std::max(x0, static_cast<int>(std::ceil(f.cx - core_r)));
  const int xb = std::min(x1 - 2, static_cast<int>(f.cx + core_r) - 2);
  const int ya = std::max(y0, static_cast<int>(std::ceil(f.cy - core_r)));
  const int yb = std::min(y1, static_cast<int>(f.cy + core_r));
  for (int y = ya; y <= yb; y += 2) {
    const uint8_t* row = raw.ptr<uint8_t>(y);
    for (int x = xa; x <= xb; ++x) {
      if (row[x] >= 254 || row[x + 2] >= 254) continue;
      ++diffs[std::abs(row[x] - row[x + 2])];
      ++m;
    }
  }
  out.noise = m >= 16 ? (kth_value(diffs, static_cast<size_t>(m / 2)) + 0.5) / (0.6745 * std::sqrt(2.0)) : 0;
}

}  // namespace decode
}  // namespace mrt

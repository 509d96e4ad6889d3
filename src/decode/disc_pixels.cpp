#include "decode/disc_pixels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "decode/simd_loops.hpp"
#include "decode/thread_buffers.hpp"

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
// A side of a camera edge clips where its white percentile would: over
// 1 - kWhiteShare of its pixels at the top, of at least this many.
constexpr int kMinClippingSidePixels = 16;

// Resized to `n` real entries plus zeros up to `padded` (only the padding
// is written here: the caller fills every real entry).
template <typename T>
void size_padded(std::vector<T>& v, size_t n, size_t padded) {
  v.resize(padded);
  std::fill(v.begin() + static_cast<std::ptrdiff_t>(n), v.end(), T{});
}

// The disc's pixels in scan order, one array per field.
struct GatheredRows {
  std::vector<double> dx, dy;     // offset from the centre in the image, px
  std::vector<float> u, v;        // offset in the marker frame, px
  std::vector<int> bucket;        // radius bucket
  std::vector<uint8_t> in_core;   // 1 within the core radius
  std::vector<uint8_t> value, site;
  std::vector<int> crop_index;
  std::vector<size_t> next;       // the next free place of each radius bucket, for the scatter
  void resize(size_t n) {
    for (auto* f : {&dx, &dy}) f->resize(n);
    for (auto* f : {&u, &v}) f->resize(n);
    for (auto* f : {&bucket, &crop_index}) f->resize(n);
    for (auto* f : {&in_core, &value, &site}) f->resize(n);
  }
};

// The marker frame's map, the core radius and the last bucket, for map_disc.
struct DiscMap {
  double m00, m01, m11;
  double core2;     // core radius squared, px
  int last_bucket;
};

// The marker-frame offsets, radius buckets and core flags of n pixels at
// image offsets (dx, dy) from the centre: MarkerFrame::to_marker's
// arithmetic, in one vector loop over the whole disc (a row's run is too
// short for one).
MRT_SIMD_CLONES void map_disc(const DiscMap& map, const double* __restrict dxs, const double* __restrict dys,
                              int n, float* __restrict u, float* __restrict v, int* __restrict bucket,
                              uint8_t* __restrict in_core) {
  const DiscMap m = map;
  for (int k = 0; k < n; ++k) {
    const double dx = dxs[k], dy = dys[k];
    const double uu = m.m00 * dx + m.m01 * dy, vv = m.m01 * dx + m.m11 * dy;
    const double rr = uu * uu + vv * vv;
    u[k] = static_cast<float>(uu);
    v[k] = static_cast<float>(vv);
    bucket[k] = vmin(m.last_bucket, static_cast<int>(std::sqrt(rr) * kBucketsPerPx));
    in_core[k] = rr < m.core2;
  }
}

// The unclipped core pixels' value sums and numbers per Bayer site, and
// the clipped pixels (the raw value at the sensor's top, 254 or 255; rare:
// glints, overexposure).
struct SiteSums {
  int sum[4], num[4];
  int clipped;
};

// (Scalar: a vector loop needs a select per site, 8 reductions and the
// bytes widened, which cost twice the instructions.)
SiteSums site_sums(const uint8_t* __restrict value, const uint8_t* __restrict site,
                   const uint8_t* __restrict in_core, int n) {
  SiteSums out{{0, 0, 0, 0}, {0, 0, 0, 0}, 0};
  for (int i = 0; i < n; ++i) {
    const int v = value[i], s = site[i];
    const int top = v >= 254 ? 1 : 0;
    const int used = in_core[i] & (1 - top);
    out.sum[s] += v * used;
    out.num[s] += used;
    out.clipped += top;
  }
  return out;
}

// Each Bayer site's gain, and its weight (0 for a site left out).
struct SiteTerms {
  float gain[4];
  float weight[4];
};

// Raw values to balanced ones in place, with each pixel's at-top flag and
// weight from its site; returns the clipped pixels of the sites kept.
MRT_SIMD_CLONES int balance_sites(const SiteTerms& terms, int n, const float* __restrict site,
                                  float* __restrict value, float* __restrict at_top, float* __restrict weight) {
  const SiteTerms t = terms;
  int clipped = 0;
#pragma omp simd reduction(+ : clipped)
  for (int i = 0; i < n; ++i) {
    const float s = site[i];
    // (A select per site: vectorises where a table lookup would not.)
    const float gain = s < 0.5f ? t.gain[0] : s < 1.5f ? t.gain[1] : s < 2.5f ? t.gain[2] : t.gain[3];
    const float w = s < 0.5f ? t.weight[0] : s < 1.5f ? t.weight[1] : s < 2.5f ? t.weight[2] : t.weight[3];
    const float raw = value[i];
    const float top = raw >= 254.0f ? 1.0f : 0.0f;
    value[i] = raw * gain;
    at_top[i] = top;
    weight[i] = w;
    clipped += static_cast<int>(top * w);
  }
  return clipped;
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
  if (in.side.empty())
    out.side.clear();
  else
    size_padded(out.side, n, padded);
  for (size_t j = 0, i = 0; j < n; ++j, i += stride) {
    if (!in.side.empty()) out.side[j] = in.side[i];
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

MRT_SIMD_CLONES void collect_disc_pixels(const Image& raw, const Rect& valid, const MarkerFrame& f,
                                         double max_r, double core_r, DiscPixels& out, const RegionSplit& split) {
  out.dx.clear();
  out.dy.clear();
  out.value.clear();
  out.weight.clear();
  out.site.clear();
  out.at_top.clear();
  out.crop_index.clear();
  out.side.clear();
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
  // Gathered in scan order (one array per field, so that the whole disc's
  // offsets are mapped in one vector loop), then put in order of their radius
  // (buckets of 1 / kBucketsPerPx px), so that "the pixels within r" is a
  // prefix.
  GatheredRows& g = thread_buffers<GatheredRows>();
  g.resize(cap);
  const int buckets = static_cast<int>(std::ceil(max_r * kBucketsPerPx)) + 1;
  out.bucket_end.assign(static_cast<size_t>(buckets), 0);
  size_t* const bucket_count = out.bucket_end.data();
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
  const DiscMap map{f.m00, f.m01, f.m11, core2, buckets - 1};
  for (int y = y0; y <= y1; ++y) {
    const uint8_t* row = raw.ptr<uint8_t>(y);
    const double ddy = y - f.cy;
    const double b = qb * ddy, c = qc * ddy * ddy - r2, disc = b * b - qa * c;
    if (disc <= 0) continue;
    const double root = std::sqrt(disc);
    auto radius2 = [&](int x) {
      double u, v;
      f.to_marker(x - f.cx, ddy, u, v);
      return u * u + v * v;
    };
    int xa = std::max(x0, static_cast<int>(std::floor(f.cx + (-b - root) / qa)) - 1);
    int xb = std::min(x1, static_cast<int>(std::ceil(f.cx + (-b + root) / qa)) + 1);
    while (xa <= xb && radius2(xa) >= r2) ++xa;
    while (xb >= xa && radius2(xb) >= r2) --xb;
    if (xb < xa) continue;
    const int run = xb - xa + 1;
    const int row_site = (y & 1) << 1;
    // The run's pixels by column parity, counted at once.
    at[row_site | (xa & 1)] += (run + 1) / 2;
    at[row_site | ((xa + 1) & 1)] += run / 2;
    std::memcpy(g.value.data() + n, row + xa, static_cast<size_t>(run));
    double* const dx = g.dx.data() + n;
    double* const dy = g.dy.data() + n;
    uint8_t* const site = g.site.data() + n;
    int* const crop_index = g.crop_index.data() + n;
    const int row_index = y * raw.cols;
    for (int k = 0; k < run; ++k) {
      const int x = xa + k;
      dx[k] = x - f.cx;
      dy[k] = ddy;
      site[k] = static_cast<uint8_t>(row_site | (x & 1));
      crop_index[k] = row_index + x;
    }
    n += static_cast<size_t>(run);
  }
  if (n == 0) return;
  const int count = static_cast<int>(n);
  map_disc(map, g.dx.data(), g.dy.data(), count, g.u.data(), g.v.data(), g.bucket.data(), g.in_core.data());
  for (size_t i = 0; i < n; ++i) ++bucket_count[g.bucket[i]];
  const SiteSums sums = site_sums(g.value.data(), g.site.data(), g.in_core.data(), count);
  for (int s = 0; s < 4; ++s) {
    sum[s] = sums.sum[s];
    num[s] = sums.num[s];
  }
  if (sums.clipped > 0)
    for (size_t i = 0; i < n; ++i) {
      if (g.value[i] < 254) continue;
      ++clipped_at[g.site[i]];
      core_clipped[g.site[i]] += g.in_core[i];
    }
  // Bucket counts to bucket ends, and the pixels scattered into order.
  size_t start = 0;
  for (size_t& e : out.bucket_end) {
    start += e;
    e = start;
  }
  std::vector<size_t>& next = g.next;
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
  {
    // The scatter moves what the gather wrote (raw values for now; the
    // site's gain and weight follow in one vector pass below).
    size_t* const next_at = next.data();
    float *const dx = out.dx.data(), *const dy = out.dy.data(), *const value = out.value.data();
    float* const site = out.site.data();
    int* const crop_index = out.crop_index.data();
    for (size_t i = 0; i < n; ++i) {
      const size_t at_i = next_at[g.bucket[i]]++;
      const int idx = g.crop_index[i];
      dx[at_i] = g.u[i];
      dy[at_i] = g.v[i];
      value[at_i] = g.value[i];
      site[at_i] = g.site[i];
      crop_index[at_i] = idx;
    }
  }
  const SiteTerms terms{{gain[0], gain[1], gain[2], gain[3]},
                        {dropped[0] ? 0.0f : 1.0f, dropped[1] ? 0.0f : 1.0f, dropped[2] ? 0.0f : 1.0f,
                         dropped[3] ? 0.0f : 1.0f}};
  const int clipped = balance_sites(terms, static_cast<int>(n), out.site.data(), out.value.data(),
                                    out.at_top.data(), out.weight.data());
  // A disc across a camera edge: each pixel's side, and the sides' levels
  // as a read measured them. A side whose white clips makes the disc's
  // white clip whatever its levels moved it to (else its clipped white
  // would pass for glints).
  bool side_white_clips = false;
  if ((split.x > x0 && split.x <= x1) || (split.y > y0 && split.y <= y1)) {
    size_padded(out.side, n, padded);
    float* const value = out.value.data();
    const float* const site = out.site.data();
    const float* const at_top = out.at_top.data();
    int side_count[4] = {0, 0, 0, 0}, side_clipped[4] = {0, 0, 0, 0};
    for (size_t i = 0; i < n; ++i) {
      const int idx = out.crop_index[i];
      const int side = split.group_of(idx % raw.cols, idx / raw.cols);
      out.side[i] = static_cast<uint8_t>(side);
      value[i] /= split.level[side][static_cast<int>(site[i])];
      ++side_count[side];
      side_clipped[side] += at_top[i] > 0;
    }
    for (int side = 0; side < 4; ++side)
      side_white_clips |= side_count[side] >= kMinClippingSidePixels &&
                          side_clipped[side] > (1 - kWhiteShare) * side_count[side];
  }
  // Raw values are 8-bit: a histogram of the balanced ones gives the
  // percentiles to a level.
  int hist[256];
  std::memset(hist, 0, sizeof hist);
  size_t kept = 0;
  {
    const float *const value = out.value.data(), *const weight = out.weight.data();
    for (size_t i = 0; i < n; ++i) {
      if (!(weight[i] > 0)) continue;
      // (Balanced values are >= 0: only the top needs the clamp.)
      ++hist[std::min(static_cast<int>(value[i] + 0.5f), 255)];
      ++kept;
    }
  }
  out.clipped = clipped;
  out.count = n;
  if (kept < 8) return;
  out.black = kth_value(hist, static_cast<size_t>(kept * kBlackShare));
  out.white = kth_value(hist, static_cast<size_t>(kept * kWhiteShare));
  // The white clips when its percentile is near the top, or when every site
  // clips over a good part of the disc; a glint clips a few pixels only.
  out.white_clips = out.white >= kClippedWhite || clipping_sites == 4 || side_white_clips;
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

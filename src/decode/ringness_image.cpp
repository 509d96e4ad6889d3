#include "decode/ringness_image.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "decode/simd_loops.hpp"

namespace mrt {
namespace decode {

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

namespace {

// Colours of a pattern's 2 x 2 block, row-major: 0 R, 1 G, 2 B.
const int kBayerLayout[4][4] = {{1, 0, 2, 1}, {0, 1, 1, 2}, {2, 1, 1, 0}, {1, 2, 0, 1}};

// Columns [x0, x1) of interior row y. Every pixel computes both the value a
// green site and a red/blue site would have and keeps the one of its own
// site (`other_site` is 0xFF at the row's red/blue sites, 0 at its green
// ones), so the loop has no branch; all of it is 8-bit (the means' sums
// 16-bit), so it vectorises 32 pixels wide. The row holds green sites and
// one of R or B; the rounding is OpenCV's bilinear demosaic's.
template <bool row_has_ring>
MRT_SIMD_CLONES void ringness_row(const uint8_t* __restrict up, const uint8_t* __restrict mid,
                                  const uint8_t* __restrict dn, const uint8_t* __restrict other_site, int x0,
                                  int x1, uint8_t* __restrict out) {
  for (int x = x0; x < x1; ++x) {
    const int left = mid[x - 1], centre = mid[x], right = mid[x + 1], above = up[x], below = dn[x];
    const int horiz = (left + right + 1) >> 1, vert = (above + below + 1) >> 1;
    const int cross = (left + right + above + below + 2) >> 2;
    const int diag = (up[x - 1] + up[x + 1] + dn[x - 1] + dn[x + 1] + 2) >> 2;
    // At a green site the ring colour lies along the row (row_has_ring) or
    // the column; at the row's other sites it is the pixel itself or the
    // diagonal mean.
    const int g_ring = row_has_ring ? horiz : vert, g_other = vmax(centre, row_has_ring ? vert : horiz);
    const int s_ring = row_has_ring ? centre : diag, s_other = row_has_ring ? vmax(cross, diag) : vmax(cross, centre);
    // max(a, b) - b: a - b clipped at 0, without leaving 8 bits.
    const uint8_t at_green = static_cast<uint8_t>(vmax(g_ring, g_other) - g_other);
    const uint8_t at_site = static_cast<uint8_t>(vmax(s_ring, s_other) - s_other);
    const uint8_t site = other_site[x];
    out[x] = static_cast<uint8_t>((at_site & site) | (at_green & ~site));
  }
}

// Neighbourhoods [x0, x1) of one row from its ringness and the next row's.
MRT_SIMD_CLONES void quad_row(const uint8_t* __restrict row, const uint8_t* __restrict next, int x0, int x1,
                              uint32_t* __restrict out) {
  for (int x = x0; x < x1; ++x)
    out[x] = static_cast<uint32_t>(row[x]) | static_cast<uint32_t>(row[x + 1]) << 8 |
             static_cast<uint32_t>(next[x]) << 16 | static_cast<uint32_t>(next[x + 1]) << 24;
}

// 0, 0xFF, 0, 0xFF, ...: other_site of a row whose green sites are the
// even columns; one entry further on, of a row whose green sites are odd.
const uint8_t* alternating_mask(int width) {
  static thread_local std::vector<uint8_t> mask;
  if (mask.size() < static_cast<size_t>(width) + 1) {
    mask.resize(static_cast<size_t>(width) + 1);
    for (size_t i = 0; i < mask.size(); ++i) mask[i] = (i & 1) ? 0xFF : 0;
  }
  return mask.data();
}

// [a, b) grown to a whole number of `step`s inside [lo, hi) where that
// fits: a partial loop step runs pixel by pixel, which costs more than the
// pixels a full one adds.
void widen(int& a, int& b, int step, int lo, int hi) {
  if (b <= a) return;
  const int span = (b - a + step - 1) / step * step;
  b = std::min(hi, a + span);
  a = std::max(lo, b - span);
}

// The widest steps of ringness_row and quad_row (AVX2: 32 and 8 pixels).
constexpr int kRingnessStep = 16, kQuadStep = 8;

}  // namespace

void ringness_from_mosaic(const cv::Mat& raw, mrt_bayer pattern, int color, cv::Mat& out,
                          const cv::Rect* roi) {
  out.create(raw.size(), CV_8UC4);
  const int w = raw.cols, h = raw.rows;
  if (raw.empty() || raw.type() != CV_8UC1) {
    out.setTo(0);
    return;
  }
  const int* layout = kBayerLayout[std::clamp(static_cast<int>(pattern), 0, 3)];
  const int ring_colour = color == 1 ? 2 : 0;
  const cv::Rect all(0, 0, w, h);
  const cv::Rect box = roi ? (*roi & all) : all;
  if (box.empty()) return;
  // Neighbourhoods of columns [qa, qb) read ringness columns [qa, qb], of
  // which the interior ones [ra, rb) are computed; the crop's outer pixels
  // are 0 (their demosaic would be extrapolated), and so is the column
  // beyond it.
  int qa = box.x, qb = box.x + box.width;
  widen(qa, qb, kQuadStep, 0, w);
  int ra = std::max(qa, 1), rb = std::min(qb + 1, w - 1);
  widen(ra, rb, kRingnessStep, 1, w - 1);
  const uint8_t* other_site = alternating_mask(w);
  static thread_local std::vector<uint8_t> ring_rows[2];
  auto ringness_of_row = [&](int y, std::vector<uint8_t>& r) {
    r.resize(static_cast<size_t>(w) + 1);
    r[0] = r[static_cast<size_t>(w) - 1] = r[static_cast<size_t>(w)] = 0;
    if (y <= 0 || y >= h - 1 || rb <= ra) {
      std::fill(r.begin() + qa, r.begin() + qb + 1, uint8_t{0});
      return;
    }
    const int even = layout[(y & 1) * 2], odd = layout[(y & 1) * 2 + 1];
    const int green_parity = even == 1 ? 0 : 1;
    const int row_colour = even == 1 ? odd : even;
    const uint8_t *up = raw.ptr<uint8_t>(y - 1), *mid = raw.ptr<uint8_t>(y), *dn = raw.ptr<uint8_t>(y + 1);
    if (row_colour == ring_colour)
      ringness_row<true>(up, mid, dn, other_site + green_parity, ra, rb, r.data());
    else
      ringness_row<false>(up, mid, dn, other_site + green_parity, ra, rb, r.data());
  };
  ringness_of_row(box.y, ring_rows[0]);
  for (int y = box.y; y < box.y + box.height; ++y) {
    std::vector<uint8_t>& row = ring_rows[(y - box.y) & 1];
    std::vector<uint8_t>& next = ring_rows[(y - box.y + 1) & 1];
    ringness_of_row(y + 1, next);
    quad_row(row.data(), next.data(), qa, qb, out.ptr<uint32_t>(y));
  }
}

}  // namespace decode
}  // namespace mrt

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
                                  int x1, float* __restrict out) {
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
    out[x] = static_cast<float>(static_cast<uint8_t>((at_site & site) | (at_green & ~site)));
  }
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

// A whole number of the widest loop steps: partial ones run pixel by
// pixel, which costs more than the pixels a full step adds.
constexpr int kRowStep = 16;

}  // namespace

void ringness_from_mosaic(const cv::Mat& raw, mrt_bayer pattern, int color, cv::Mat& out,
                          const cv::Rect* roi) {
  out.create(raw.size(), CV_32F);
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
  // The crop's outer pixels are 0 (their demosaic would be extrapolated).
  const int ya = std::max(box.y, 1), yb = std::min(box.y + box.height, h - 1);
  int xa = std::max(box.x, 1), xb = std::min(box.x + box.width, w - 1);
  if (xb > xa) {
    // Rows widened to whole loop steps where the crop's interior allows.
    const int span = (xb - xa + kRowStep - 1) / kRowStep * kRowStep;
    xb = std::min(w - 1, xa + span);
    xa = std::max(1, xb - span);
  }
  const uint8_t* other_site = alternating_mask(w);
  if (box.y == 0) std::fill(out.ptr<float>(0) + box.x, out.ptr<float>(0) + box.x + box.width, 0.0f);
  if (h > 1 && box.y + box.height == h)
    std::fill(out.ptr<float>(h - 1) + box.x, out.ptr<float>(h - 1) + box.x + box.width, 0.0f);
  for (int y = ya; y < yb; ++y) {
    float* o = out.ptr<float>(y);
    if (box.x == 0) o[0] = 0;
    if (box.x + box.width == w) o[w - 1] = 0;
    if (xb <= xa) continue;
    const int even = layout[(y & 1) * 2], odd = layout[(y & 1) * 2 + 1];
    const int green_parity = even == 1 ? 0 : 1;
    const int row_colour = even == 1 ? odd : even;
    const uint8_t *up = raw.ptr<uint8_t>(y - 1), *mid = raw.ptr<uint8_t>(y), *dn = raw.ptr<uint8_t>(y + 1);
    if (row_colour == ring_colour)
      ringness_row<true>(up, mid, dn, other_site + green_parity, xa, xb, o);
    else
      ringness_row<false>(up, mid, dn, other_site + green_parity, xa, xb, o);
  }
}

}  // namespace decode
}  // namespace mrt

#include "decode/ringness_image.hpp"

#include <algorithm>
#include <cstdint>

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
// site, so the loop has no branch and vectorises. The row holds green sites
// and one of R or B (`row_colour`); the rounding is OpenCV's bilinear
// demosaic's.
template <bool row_has_ring>
MRT_SIMD_CLONES void ringness_row(const uint8_t* __restrict up, const uint8_t* __restrict mid,
                                  const uint8_t* __restrict dn, int x0, int x1, int green_parity,
                                  float* __restrict out) {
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
    const int at_green = vmax(0, g_ring - g_other), at_site = vmax(0, s_ring - s_other);
    // Blended, not selected: GCC vectorises the product, not the select.
    const int at_other_site = (x ^ green_parity) & 1;
    out[x] = static_cast<float>(at_site * at_other_site + at_green * (1 - at_other_site));
  }
}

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
  const int xa = std::max(box.x, 1), xb = std::min(box.x + box.width, w - 1);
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
      ringness_row<true>(up, mid, dn, xa, xb, green_parity, o);
    else
      ringness_row<false>(up, mid, dn, xa, xb, green_parity, o);
  }
}

}  // namespace decode
}  // namespace mrt

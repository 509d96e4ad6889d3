#include "decode/ringness_image.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "decode/simd_loops.hpp"
#include "decode/thread_buffers.hpp"

namespace mrt {
namespace decode {

namespace {

// Colours of a pattern's 2 x 2 block, row-major: 0 R, 1 G, 2 B.
const int kBayerLayout[4][4] = {{1, 0, 2, 1}, {0, 1, 1, 2}, {2, 1, 1, 0}, {1, 2, 0, 1}};

// Which sites of a mosaic row hold what, by row parity: whether its
// red/blue sites are the ring's colour, and the column parity of its green
// sites.
struct RowSites {
  bool has_ring[2];
  int green_parity[2];
};

// Columns [x0, x1) of one interior row's ringness. Every pixel computes
// both the value a green site and a red/blue site would have and keeps the
// one of its own site (`other_site` is 0xFF at the row's red/blue sites, 0
// at its green ones), so the loop has no branch; all of it is 8-bit (the
// means' sums 16-bit), so it vectorises 32 pixels wide. The rounding is
// OpenCV's bilinear demosaic's. Inlined into ringness_rows' clones.
template <bool row_has_ring>
inline void ringness_row(const uint8_t* __restrict up, const uint8_t* __restrict mid, const uint8_t* __restrict dn,
                         const uint8_t* __restrict other_site, int x0, int x1, uint8_t* __restrict out) {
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

// Interior rows [y0, y1), columns [x0, x1): row y's ringness at
// ring + (y - y0) * ring_step. One call for all rows: a call per row would
// cost as much as a row's pixels.
MRT_SIMD_CLONES void ringness_rows(const uint8_t* __restrict raw, ptrdiff_t raw_step, int y0, int y1, int x0,
                                   int x1, const RowSites& sites, const uint8_t* __restrict alternating,
                                   uint8_t* __restrict ring, ptrdiff_t ring_step) {
  for (int y = y0; y < y1; ++y) {
    const uint8_t* up = raw + (y - 1) * raw_step;
    const uint8_t* mid = raw + y * raw_step;
    const uint8_t* dn = raw + (y + 1) * raw_step;
    const uint8_t* other_site = alternating + sites.green_parity[y & 1];
    uint8_t* out = ring + (y - y0) * ring_step;
    if (sites.has_ring[y & 1])
      ringness_row<true>(up, mid, dn, other_site, x0, x1, out);
    else
      ringness_row<false>(up, mid, dn, other_site, x0, x1, out);
  }
}

// Neighbourhoods of `rows` rows, columns [x0, x1), from rows + 1 rows of
// ringness (columns [x0, x1]): each row's pixels paired with their right
// neighbours first ((x, y) low, (x + 1, y) high), then each row's pairs
// with the next row's.
MRT_SIMD_CLONES void neighbourhood_rows(const uint8_t* __restrict ring, ptrdiff_t ring_step, int rows, int x0,
                                        int x1, uint16_t* __restrict pairs, ptrdiff_t pair_step,
                                        uint32_t* __restrict out, ptrdiff_t out_step) {
  for (int r = 0; r <= rows; ++r) {
    const uint8_t* row = ring + r * ring_step;
    uint16_t* pair = pairs + r * pair_step;
    for (int x = x0; x < x1; ++x) pair[x] = static_cast<uint16_t>(row[x] | row[x + 1] << 8);
  }
  for (int r = 0; r < rows; ++r) {
    const uint16_t* pair = pairs + r * pair_step;
    const uint16_t* next = pair + pair_step;
    uint32_t* quad = out + r * out_step;
    for (int x = x0; x < x1; ++x) quad[x] = static_cast<uint32_t>(pair[x]) | static_cast<uint32_t>(next[x]) << 16;
  }
}

// The alternating mask's bytes, kept from call to call.
struct RowMask {
  std::vector<uint8_t> mask;
};

// ringness_from_mosaic's rows: the ringness bytes and the neighbourhood pairs.
struct NeighbourhoodBuffers {
  std::vector<uint8_t> ring;
  std::vector<uint16_t> pairs;
};

// 0, 0xFF, 0, 0xFF, ...: other_site of a row whose green sites are the
// even columns; one entry further on, of a row whose green sites are odd.
const uint8_t* alternating_mask(int width) {
  std::vector<uint8_t>& mask = thread_buffers<RowMask>().mask;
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

// Steps that the AVX2 loops of ringness_rows and neighbourhood_rows run
// whole (32 and 16 wide, and the 16-wide remainder loop).
constexpr int kRingnessStep = 16, kQuadStep = 16;

}  // namespace

void ringness_from_mosaic(const Image& raw, mrt_bayer pattern, int color, Image& out,
                          const Rect* roi) {
  out.create(raw.size(), kQuad8);
  const int w = raw.cols, h = raw.rows;
  if (raw.empty() || raw.type() != kGray8) {
    out.setTo(0);
    return;
  }
  const int* layout = kBayerLayout[std::clamp(static_cast<int>(pattern), 0, 3)];
  const int ring_colour = color == 1 ? 2 : 0;
  const Rect all(0, 0, w, h);
  const Rect box = roi ? (*roi & all) : all;
  if (box.empty()) return;
  // Neighbourhoods of columns [qa, qb) read ringness columns [qa, qb], of
  // which the interior ones [ra, rb) are computed; the crop's outer pixels
  // are 0 (their demosaic would be extrapolated), and so is the column
  // beyond it.
  int qa = box.x, qb = box.x + box.width;
  widen(qa, qb, kQuadStep, 0, w);
  int ra = std::max(qa, 1), rb = std::min(qb + 1, w - 1);
  widen(ra, rb, kRingnessStep, 1, w - 1);
  // Ringness rows box.y .. box.y + box.height, columns [0, w]; the ones
  // outside the crop's interior are 0.
  const int rows = box.height;
  const ptrdiff_t ring_step = w + 1;
  NeighbourhoodBuffers& buffers = thread_buffers<NeighbourhoodBuffers>();
  std::vector<uint8_t>& ring = buffers.ring;
  std::vector<uint16_t>& pairs = buffers.pairs;
  ring.resize(static_cast<size_t>(rows + 1) * static_cast<size_t>(ring_step));
  pairs.resize(static_cast<size_t>(rows + 1) * static_cast<size_t>(w));
  for (int r = 0; r <= rows; ++r) {
    uint8_t* row = &ring[static_cast<size_t>(r * ring_step)];
    row[0] = row[w - 1] = row[w] = 0;
    const int y = box.y + r;
    if (y <= 0 || y >= h - 1 || rb <= ra) std::fill(row + qa, row + qb + 1, uint8_t{0});
  }
  RowSites sites{};
  for (int parity = 0; parity < 2; ++parity) {
    const int even = layout[parity * 2], odd = layout[parity * 2 + 1];
    sites.green_parity[parity] = even == 1 ? 0 : 1;
    sites.has_ring[parity] = (even == 1 ? odd : even) == ring_colour;
  }
  const int ya = std::max(box.y, 1), yb = std::min(box.y + rows + 1, h - 1);
  if (ya < yb && ra < rb)
    ringness_rows(raw.ptr<uint8_t>(0), static_cast<ptrdiff_t>(raw.step), ya, yb, ra, rb, sites, alternating_mask(w),
                  &ring[static_cast<size_t>((ya - box.y) * ring_step)], ring_step);
  neighbourhood_rows(ring.data(), ring_step, rows, qa, qb, pairs.data(), w, out.ptr<uint32_t>(box.y),
                     static_cast<ptrdiff_t>(out.step / sizeof(uint32_t)));
}

}  // namespace decode
}  // namespace mrt

// Pipeline step 5: 3x3 Sobel of each colour bit of the mask, thresholded to
// an edge bit. Large filled colour areas keep only their outlines.
//
// Each work-item handles MRT_PIXEL_VEC consecutive pixels in each of
// MRT_PIXEL_ROWS rows, as vectors (explicit SIMD, see segment.cl).

// Both colour bits are worked on at once, one per nibble of each byte
// (bit 0 -> 0x01, bit 1 -> 0x10), and each mask row is reduced once to what
// the three output rows around it need:
//   h = right - left + 1  (0..2 per nibble; gx = h(top) + 2 h(mid) + h(bottom) - 4)
//   s = left + 2 centre + right  (0..4; gy = s(bottom) - s(top))
// No nibble ever leaves 0..15, so nothing carries between the colours.
typedef struct {
  mrt_vuchar h, s;
  int any;  // whether a mask byte of the row's three vectors is set
} mrt_sobel_row;

MRT_INLINE mrt_vuchar mrt_nibble_bits(mrt_vuchar m) {
  return (m & (uchar)1) | ((m & (uchar)2) << (uchar)3);
}

MRT_INLINE mrt_sobel_row mrt_sobel_reduce(mrt_vuchar l, mrt_vuchar c, mrt_vuchar r) {
  mrt_vuchar pl = mrt_nibble_bits(l), pc = mrt_nibble_bits(c), pr = mrt_nibble_bits(r);
  mrt_sobel_row row;
  row.h = pr + (uchar)0x11 - pl;
  row.s = pl + pc + pc + pr;
  row.any = mrt_any_vuchar(l | c | r);
  return row;
}

// |gx| + |gy| (or gx^2 + gy^2) >= limit per lane, -1 / 0, from the nibbles
// gx + 4 and gy + 4 (0..8) of one colour.
MRT_INLINE mrt_vchar mrt_edge_test(mrt_vuchar gx4, mrt_vuchar gy4, int limit, int exact) {
  mrt_vchar gx = MRT_AS_VCHAR(gx4) - (char)4, gy = MRT_AS_VCHAR(gy4) - (char)4;
  mrt_vchar m;
  if (exact) {
    m = gx * gx + gy * gy;
  } else {
    m = (gx < (char)0 ? -gx : gx) + (gy < (char)0 ? -gy : gy);
  }
  return m >= (char)limit;
}

// Edge bits (bit c for colour c) of the rows top, mid, bottom.
MRT_INLINE mrt_vuchar mrt_sobel_edges(mrt_sobel_row t, mrt_sobel_row m, mrt_sobel_row b, int limit,
                                      int exact) {
  mrt_vuchar gx4 = t.h + m.h + m.h + b.h;
  mrt_vuchar gy4 = b.s + (uchar)0x44 - t.s;
  mrt_vchar e0 = mrt_edge_test(gx4 & (uchar)0x0f, gy4 & (uchar)0x0f, limit, exact);
  mrt_vchar e1 = mrt_edge_test(gx4 >> (uchar)4, gy4 >> (uchar)4, limit, exact);
  return MRT_AS_VUCHAR((e0 & (char)1) | (e1 & (char)2));
}

// Left, centre and right neighbours of pixels x0 ... of one mask row,
// plain vector loads when `fast` (x0 >= 1 and x0 + MRT_PIXEL_VEC < width),
// else clamped per lane (lanes past the width repeat the last pixel).
MRT_INLINE void mrt_mask_row3(__global const uchar* row, int width, int x0, int fast,
                              mrt_vuchar* l, mrt_vuchar* c, mrt_vuchar* r) {
  if (fast) {
    *l = mrt_vload(row + x0 - 1);
    *c = mrt_vload(row + x0);
    *r = mrt_vload(row + x0 + 1);
  } else {
    uchar t[3][MRT_PIXEL_VEC];
    for (int i = 0; i < MRT_PIXEL_VEC; ++i) {
      int x = mrt_min(x0 + i, width - 1);
      t[0][i] = row[mrt_max(x - 1, 0)];
      t[1][i] = row[x];
      t[2][i] = row[mrt_min(x + 1, width - 1)];
    }
    *l = MRT_VLOAD(0, t[0]);
    *c = MRT_VLOAD(0, t[1]);
    *r = MRT_VLOAD(0, t[2]);
  }
}

// Launch: 2-D, local (MRT_PIXEL_LX, MRT_PIXEL_LY), global covering
// (ceil(width / MRT_PIXEL_VEC), ceil(height / MRT_PIXEL_ROWS)) rounded up to
// it. Both colour bits are always processed; borders are clamped. Blocks
// with no mask pixel within one pixel (mask_flags, from segment_colors) are
// written as 0; edge_flags gets the block map of the edges, and holds on
// entry the map of what edges holds now (prelude.cl). Either may be NULL.
__kernel __attribute__((reqd_work_group_size(MRT_PIXEL_LX, MRT_PIXEL_LY, 1)))
void sobel_edges(__global const uchar* mask, int width, int height, int threshold, int exact,
                 __global uchar* edges, __global const uchar* mask_flags, __global uchar* edge_flags) {
  int x0 = get_global_id(0) * MRT_PIXEL_VEC;
  int y0 = get_global_id(1) * MRT_PIXEL_ROWS;
  if (x0 >= width || y0 >= height) return;
  // Per item: all items but those at the left and right frame edges read
  // plain vectors; clamping the rows costs nothing either way.
  int fast = x0 >= 1 && x0 + MRT_PIXEL_VEC < width;
  int aligned = width % MRT_PIXEL_VEC == 0;
  int limit = mrt_sobel_limit(threshold, exact);
  int block = get_global_id(1) * mrt_block_cols(width) + get_global_id(0);
  int dirty = mrt_block_dirty(edge_flags, block);
  // No mask pixel within one pixel of the block: its edges are all 0.
  if (mask_flags && limit > 0 &&
      !mrt_blocks_near(mask_flags, width, height, get_global_id(0), get_global_id(1), 1)) {
    for (int j = 0; dirty && j < MRT_PIXEL_ROWS && y0 + j < height; ++j)
      mrt_store_vuchar_row((mrt_vuchar)(0), edges + (y0 + j) * width + x0, width - x0, aligned);
    if (edge_flags) edge_flags[block] = 0;
    return;
  }
  mrt_vuchar seen = (mrt_vuchar)(0);
  // A window of three reduced rows slides down the item's rows: one row
  // load and reduction each.
  mrt_vuchar l, c, r;
  mrt_mask_row3(mask + mrt_max(y0 - 1, 0) * width, width, x0, fast, &l, &c, &r);
  mrt_sobel_row top = mrt_sobel_reduce(l, c, r);
  mrt_mask_row3(mask + y0 * width, width, x0, fast, &l, &c, &r);
  mrt_sobel_row mid = mrt_sobel_reduce(l, c, r);
  for (int j = 0; j < MRT_PIXEL_ROWS; ++j) {
    int y = y0 + j;
    if (y >= height) break;
    mrt_mask_row3(mask + mrt_min(y + 1, height - 1) * width, width, x0, fast, &l, &c, &r);
    mrt_sobel_row bottom = mrt_sobel_reduce(l, c, r);
    // Windows of unset mask bytes only (most of a frame) have no gradient,
    // so no edges unless the limit is 0.
    int busy = top.any | mid.any | bottom.any | (limit == 0);
    mrt_vuchar out = busy ? mrt_sobel_edges(top, mid, bottom, limit, exact) : (mrt_vuchar)(0);
    __global uchar* dst = edges + y * width + x0;
    if (dirty || (busy && mrt_any_vuchar(out))) mrt_store_vuchar_row(out, dst, width - x0, aligned);
    // Lanes past the width are not stored and do not count.
    seen |= out & MRT_AS_VUCHAR(MRT_CONVERT(char)(x0 + MRT_LANES < width));
    top = mid;
    mid = bottom;
  }
  if (edge_flags) edge_flags[block] = (uchar)mrt_any_vuchar(seen);
}

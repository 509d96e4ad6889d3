// Pipeline steps 1-4 in one pass: bilinear debayer, RGB -> HSV, colour mask
// and the optional 2x downscale. Fusing them means the full-resolution RGB
// image never exists, and with step 2 only the kept pixels are computed.
//
// Each work-item handles MRT_PIXEL_VEC consecutive sites in each of
// MRT_PIXEL_ROWS rows, a row of sites at a time in vector registers
// (mrt_vuchar / mrt_vint lanes), so the work is SIMD on CPUs without relying
// on PoCL's work-group vectoriser; GPUs and FPGAs just see short vectors.
// Items use plain vector loads, the left frame edge's with its mirrored
// neighbour moved in by a shuffle; only items at a right edge that ends
// mid-vector gather their neighbourhoods lane by lane (mirrored).

MRT_INLINE int mrt_mosaic_at(__global const uchar* mosaic, int stride, int width, int height, int x,
                             int y) {
  return mosaic[mrt_reflect101(y, height) * stride + mrt_reflect101(x, width)];
}

// The 3x3 neighbourhoods of MRT_PIXEL_VEC sites, one vector per neighbour.
typedef struct {
  mrt_vuchar ul, u, ur, l, c, r, dl, d, dr;
} mrt_window;

// Lane i of a vector to lane i + 1, lane 0 taking lane `first`: the left
// neighbours of the sites at the frame's left edge, whose first one is
// mirrored (reflect-101: x = -1 reads x = 1).
#if MRT_PIXEL_VEC == 16
#define MRT_SHIFT_IN(first) ((uchar16)(first, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14))
#elif MRT_PIXEL_VEC == 8
#define MRT_SHIFT_IN(first) ((uchar8)(first, 0, 1, 2, 3, 4, 5, 6))
#else
#define MRT_SHIFT_IN(first) ((uchar4)(first, 0, 1, 2))
#endif

// Left, centre and right neighbours of the sites x0, x0 + step, ... of one
// row, for step 1 and step 2 (even and odd lanes of two loads). q is the
// row at x0 - 1 (reads q[0 .. (MRT_PIXEL_VEC - 1) * step + 2]), or, with
// `left` (x0 = 0), the row at x0 (reads q[0 .. (MRT_PIXEL_VEC - 1) * step +
// 1]): site 0's left neighbour is then its mirrored right one.
MRT_INLINE void mrt_row3(__global const uchar* q, int step, int left, mrt_vuchar* l, mrt_vuchar* c,
                         mrt_vuchar* r) {
  if (left) {
    if (step == 2) {
      mrt_vuchar a = mrt_vload(q), b = mrt_vload(q + MRT_PIXEL_VEC);
      *c = (mrt_vuchar)(a.even, b.even);
      *r = (mrt_vuchar)(a.odd, b.odd);
      *l = shuffle(*r, MRT_SHIFT_IN(0));  // x - 1: the odd byte before; x = -1 reads 1
    } else {
      *c = mrt_vload(q);
      *r = mrt_vload(q + 1);
      *l = shuffle(*c, MRT_SHIFT_IN(1));  // x - 1: the byte before; x = -1 reads 1
    }
    return;
  }
  if (step == 2) {
    mrt_vuchar a = mrt_vload(q), b = mrt_vload(q + MRT_PIXEL_VEC);
    mrt_vuchar e = mrt_vload(q + 1), f = mrt_vload(q + MRT_PIXEL_VEC + 1);
    *l = (mrt_vuchar)(a.even, b.even);
    *c = (mrt_vuchar)(e.even, f.even);
    *r = (mrt_vuchar)(e.odd, f.odd);
  } else {
    *l = mrt_vload(q);
    *c = mrt_vload(q + 1);
    *r = mrt_vload(q + 2);
  }
}

// Lane-wise greatest and least of three byte vectors.
MRT_INLINE void mrt_minmax3(mrt_vuchar a, mrt_vuchar b, mrt_vuchar c, mrt_vuchar* hi, mrt_vuchar* lo) {
  mrt_vuchar h = a > b ? a : b, l = a < b ? a : b;
  *hi = h > c ? h : c;
  *lo = l < c ? l : c;
}

// The greatest and least byte of each lane's three window columns in one
// mosaic row: all the colour pre-test needs of a row. The row loop carries
// only these (not the row's neighbours), so that nothing is spilled; the
// few windows that pass load their rows again for the debayer.
typedef struct {
  mrt_vuchar hi, lo;
} mrt_row_range;

MRT_INLINE mrt_row_range mrt_row_range_at(__global const uchar* q, int step, int left) {
  mrt_vuchar l, c, r;
  mrt_row3(q, step, left, &l, &c, &r);
  mrt_row_range o;
  mrt_minmax3(l, c, r, &o.hi, &o.lo);
  return o;
}

// The window of the kept sites from the rows above (up), at (at) and below
// (dn) them, each pointing at the mosaic byte left of the item's first site
// (at the first site itself with `left`, as mrt_row3).
MRT_INLINE mrt_window mrt_window_at(__global const uchar* up, __global const uchar* at,
                                    __global const uchar* dn, int step, int left) {
  mrt_window w;
  mrt_row3(up, step, left, &w.ul, &w.u, &w.ur);
  mrt_row3(at, step, left, &w.l, &w.c, &w.r);
  mrt_row3(dn, step, left, &w.dl, &w.d, &w.dr);
  return w;
}

// The windows of the sites (ox0 + i) * step, y for i < MRT_PIXEL_VEC, with
// out-of-frame neighbours mirrored reflect-101 (so they keep their colour).
// Lanes at or past out_width repeat the last site and must not be stored.
MRT_INLINE mrt_window mrt_load_window(__global const uchar* mosaic, int stride, int width,
                                      int height, int step, int ox0, int out_width, int y) {
  mrt_window w;
  int x0 = ox0 * step;
  int ym = mrt_reflect101(y - 1, height), yp = mrt_reflect101(y + 1, height);
  // Decided per item: all but the items at the left and right frame edges
  // read plain vectors; row mirroring costs nothing either way.
  if ((step == 1 || step == 2) && x0 >= 1 && ox0 + MRT_PIXEL_VEC <= out_width &&
      x0 + (MRT_PIXEL_VEC - 1) * step + 1 < width) {
    mrt_row3(mosaic + ym * stride + x0 - 1, step, 0, &w.ul, &w.u, &w.ur);
    mrt_row3(mosaic + y * stride + x0 - 1, step, 0, &w.l, &w.c, &w.r);
    mrt_row3(mosaic + yp * stride + x0 - 1, step, 0, &w.dl, &w.d, &w.dr);
  } else {
    uchar t[9][MRT_PIXEL_VEC];
    for (int i = 0; i < MRT_PIXEL_VEC; ++i) {
      int x = mrt_min(ox0 + i, out_width - 1) * step;
      t[0][i] = (uchar)mrt_mosaic_at(mosaic, stride, width, height, x - 1, y - 1);
      t[1][i] = (uchar)mrt_mosaic_at(mosaic, stride, width, height, x, y - 1);
      t[2][i] = (uchar)mrt_mosaic_at(mosaic, stride, width, height, x + 1, y - 1);
      t[3][i] = (uchar)mrt_mosaic_at(mosaic, stride, width, height, x - 1, y);
      t[4][i] = (uchar)mrt_mosaic_at(mosaic, stride, width, height, x, y);
      t[5][i] = (uchar)mrt_mosaic_at(mosaic, stride, width, height, x + 1, y);
      t[6][i] = (uchar)mrt_mosaic_at(mosaic, stride, width, height, x - 1, y + 1);
      t[7][i] = (uchar)mrt_mosaic_at(mosaic, stride, width, height, x, y + 1);
      t[8][i] = (uchar)mrt_mosaic_at(mosaic, stride, width, height, x + 1, y + 1);
    }
    w.ul = MRT_VLOAD(0, t[0]);
    w.u = MRT_VLOAD(0, t[1]);
    w.ur = MRT_VLOAD(0, t[2]);
    w.l = MRT_VLOAD(0, t[3]);
    w.c = MRT_VLOAD(0, t[4]);
    w.r = MRT_VLOAD(0, t[5]);
    w.dl = MRT_VLOAD(0, t[6]);
    w.d = MRT_VLOAD(0, t[7]);
    w.dr = MRT_VLOAD(0, t[8]);
  }
  return w;
}

// Bilinear debayer (REFERENCE.md step 1) of the window's centres, at the
// site columns x (per lane) of row y, rounded to integers.
MRT_INLINE void mrt_debayer_vec(mrt_window w, int bayer, mrt_vint x, int y, mrt_vint* r_out,
                                mrt_vint* g_out, mrt_vint* b_out) {
  mrt_vint ul = MRT_CONVERT(int)(w.ul), u = MRT_CONVERT(int)(w.u), ur = MRT_CONVERT(int)(w.ur);
  mrt_vint l = MRT_CONVERT(int)(w.l), c = MRT_CONVERT(int)(w.c), r = MRT_CONVERT(int)(w.r);
  mrt_vint dl = MRT_CONVERT(int)(w.dl), d = MRT_CONVERT(int)(w.d), dr = MRT_CONVERT(int)(w.dr);
  mrt_vint cross = (l + r + u + d + 2) >> 2;
  mrt_vint diag = (ul + ur + dl + dr + 2) >> 2;
  mrt_vint row = (l + r + 1) >> 1;
  mrt_vint col = (u + d + 1) >> 1;
  int2 red = mrt_bayer_red_site(bayer);
  mrt_vint off_x = (x & 1) != red.x;  // -1 in lanes off the red column
  if ((y & 1) == red.y) {
    // Red row: red sites, and green ones with red left and right.
    *r_out = off_x ? row : c;
    *g_out = off_x ? c : cross;
    *b_out = off_x ? col : diag;
  } else {
    // Blue row: blue sites off the red column, green ones with blue beside.
    *r_out = off_x ? diag : col;
    *g_out = off_x ? cross : c;
    *b_out = off_x ? c : row;
  }
}

// The same for windows whose sites all have one colour, that of site (x, y):
// with an even step every kept site has the parity of the first. Only the
// interpolations that colour needs are computed.
MRT_INLINE void mrt_debayer_site_vec(mrt_window w, int bayer, int x, int y, mrt_vint* r_out,
                                     mrt_vint* g_out, mrt_vint* b_out) {
  int2 red = mrt_bayer_red_site(bayer);
  int off_x = (x & 1) != red.x, red_row = (y & 1) == red.y;
  mrt_vint c = MRT_CONVERT(int)(w.c);
  if (red_row == !off_x) {
    // A red or a blue site: the other two from the cross and the diagonal.
    mrt_vint l = MRT_CONVERT(int)(w.l), r = MRT_CONVERT(int)(w.r);
    mrt_vint u = MRT_CONVERT(int)(w.u), d = MRT_CONVERT(int)(w.d);
    mrt_vint ul = MRT_CONVERT(int)(w.ul), ur = MRT_CONVERT(int)(w.ur);
    mrt_vint dl = MRT_CONVERT(int)(w.dl), dr = MRT_CONVERT(int)(w.dr);
    mrt_vint cross = (l + r + u + d + 2) >> 2;
    mrt_vint diag = (ul + ur + dl + dr + 2) >> 2;
    *g_out = cross;
    *r_out = red_row ? c : diag;
    *b_out = red_row ? diag : c;
  } else {
    // A green site: red and blue from its row and its column.
    mrt_vint row = (MRT_CONVERT(int)(w.l) + MRT_CONVERT(int)(w.r) + 1) >> 1;
    mrt_vint col = (MRT_CONVERT(int)(w.u) + MRT_CONVERT(int)(w.d) + 1) >> 1;
    *g_out = c;
    *r_out = red_row ? row : col;
    *b_out = red_row ? col : row;
  }
}

// Whether any lane of a -1 / 0 mask is set (an OR of halves: the any()
// builtin is a library call on PoCL 3.1).
MRT_INLINE int mrt_any(mrt_vint m) {
#if MRT_PIXEL_VEC == 16
  int8 a = m.lo | m.hi;
  int4 b = a.lo | a.hi;
#elif MRT_PIXEL_VEC == 8
  int4 b = m.lo | m.hi;
#else
  int4 b = m;
#endif
  int2 c = b.lo | b.hi;
  return (c.x | c.y) != 0;
}

// The packed HSV range and the division-free comparisons are those of the
// prelude's mrt_rgb_in_range (see there). Lane-wise form of it (same integer
// comparisons, as selects): -1 where the colour is in the range, 0 elsewhere.
MRT_INLINE mrt_vint mrt_in_range_vec(mrt_vint r, mrt_vint g, mrt_vint b, uint lo, uint hi) {
  mrt_vint v = r > g ? r : g;
  v = v > b ? v : b;
  mrt_vint mn = r < g ? r : g;
  mn = mn < b ? mn : b;
  mrt_vint d = v - mn;
  int h_lo = (int)(lo & 0xffu), s_lo = (int)((lo >> 8) & 0xffu), v_lo = (int)((lo >> 16) & 0xffu);
  int h_hi = (int)(hi & 0xffu), s_hi = (int)((hi >> 8) & 0xffu), v_hi = (int)((hi >> 16) & 0xffu);
  mrt_vint all = (mrt_vint)(-1);

  mrt_vint v_ok = (v >= v_lo) & (v <= v_hi);
  // S >= k <=> 2 * 255 d + v >= 2 v k; S = 0 when V = 0, where only k = 0
  // passes.
  mrt_vint v_nz = v != 0;
  mrt_vint sv = 510 * d + v;
  mrt_vint s_ge_lo = s_lo == 0 ? all : (v_nz & (sv >= v * (2 * s_lo)));
  mrt_vint s_gt_hi = v_nz & (sv >= v * (2 * (s_hi + 1)));
  mrt_vint vs_ok = v_ok & s_ge_lo & ~s_gt_hi;
  // Most of a frame (floor, lines) fails on S or V already: the hue tests,
  // the dearer half, run only for vectors with a lane still in.
  if (!mrt_any(vs_ok)) return (mrt_vint)(0);

  // Hue numerator; ties between channels pick red, then green, as OpenCV
  // does.
  mrt_vint n = (v == r) ? ((g >= b) ? g - b : g - b + 6 * d) : ((v == g) ? b - r + 2 * d : r - g + 4 * d);
  // H >= k <=> k <= 0 or (d != 0, 60 n + d >= 2 d k and raw H != 180: a
  // raw 180 means H = 0).
  mrt_vint hn = 60 * n + d;
  mrt_vint hue_ok = (d != 0) & ~(hn >= 360 * d);
  int k_lo = h_lo, k_hi = h_hi + 1;
  mrt_vint h_ge_lo = k_lo <= 0 ? all : (hue_ok & (hn >= d * (2 * k_lo)));
  mrt_vint h_le_hi = ~(k_hi <= 0 ? all : (hue_ok & (hn >= d * (2 * k_hi))));
  mrt_vint h_ok = (h_lo <= h_hi) ? (h_ge_lo & h_le_hi) : (h_ge_lo | h_le_hi);
  return vs_ok & h_ok;
}

// White balance: per region of the frame, channel gains in fixed point
// (MRT_WB_ONE = 1.0), packed R | G << 10 | B << 20 into one uint of the
// wb_gains table (src/decode/white_balance.hpp packs them). Regions are
// wb_region_width x wb_region_height full-resolution pixels, multiples of
// the largest item, so each item lies in one region and reads one entry.
#define MRT_WB_SHIFT 8
#define MRT_WB_ONE (1 << MRT_WB_SHIFT)
#define MRT_WB_FIELD_BITS 10
#define MRT_WB_FIELD_MASK ((1u << MRT_WB_FIELD_BITS) - 1u)
#define MRT_WB_IDENTITY \
  ((uint)MRT_WB_ONE | ((uint)MRT_WB_ONE << MRT_WB_FIELD_BITS) | ((uint)MRT_WB_ONE << (2 * MRT_WB_FIELD_BITS)))

MRT_INLINE int mrt_wb_gain(uint wb, int channel) {
  return (int)((wb >> (channel * MRT_WB_FIELD_BITS)) & MRT_WB_FIELD_MASK);
}

// The gains entry of the region holding full-resolution pixel (x, y).
MRT_INLINE uint mrt_region_gains(__global const uint* wb_gains, int wb_cols, int wb_rows, int wb_region_width,
                                 int wb_region_height, int x, int y) {
  int col = mrt_min(x / wb_region_width, wb_cols - 1);
  int row = mrt_min(y / wb_region_height, wb_rows - 1);
  return wb_gains[row * wb_cols + col];
}

// A debayered channel times its gain, rounded, clipped at 255: with gain
// MRT_WB_ONE the channel itself.
MRT_INLINE mrt_vint mrt_apply_gain(mrt_vint c, int gain) {
  mrt_vint v = (c * gain + (MRT_WB_ONE / 2)) >> MRT_WB_SHIFT;
  return v < 255 ? v : (mrt_vint)(255);
}

// What a pixel of any of the frame's colour ranges must have, however it
// is debayered: V >= v_min and, from S = round(255 d / V) >= s_lo, 510 d >=
// V (2 s_lo - 1), so d >= v_min k / 510 (d_min) and, per pixel, d >= V k /
// 510 with k = 2 s_lo - 1 (the least over the ranges; 0 where a range takes
// any saturation). The second bound is the per-lane one: a bright floor's
// noise spreads a window's bytes by more than d_min, but not by a quarter
// of its brightness as a ring colour (s_lo = 70) needs.
typedef struct mrt_colour_bound {
  int v_min;  // least v_lo of the ranges
  int d_min;  // least max - min: ceil(v_min k / 510)
  int k;      // least 2 s_lo - 1 of the ranges, >= 0
} mrt_colour_bound;

MRT_INLINE int mrt_range_spread_slope(uint lo) {
  int s_lo = (int)((lo >> 8) & 0xffu);
  return s_lo == 0 ? 0 : 2 * s_lo - 1;
}

MRT_INLINE mrt_colour_bound mrt_colour_bound_of(uint range0_lo, uint range1_lo, int num_colors) {
  mrt_colour_bound b;
  b.v_min = (int)((range0_lo >> 16) & 0xffu);
  b.k = mrt_range_spread_slope(range0_lo);
  if (num_colors == 2) {
    b.v_min = mrt_min(b.v_min, (int)((range1_lo >> 16) & 0xffu));
    b.k = mrt_min(b.k, mrt_range_spread_slope(range1_lo));
  }
  b.d_min = (b.v_min * b.k + 509) / 510;
  return b;
}

// Whether any site may hold a colour of the ranges, given the greatest (hi)
// and least (lo) byte of each lane's 3 x 3 window. Each debayered channel
// is a rounded mean of window bytes, so it lies between them: V <= hi, V >=
// lo and max - min <= hi - lo. Where the spread is too small for V (or hi
// too dark), no lane can be in any range. Grey, white and black floor fail
// this byte test, and the int32 debayer and HSV tests run only where colour
// may be. The per-lane bound, spread >= max(lo, v_min) k / 510, is taken
// as spread >= (max(lo, v_min) slope) >> 8 with slope = floor(256 k / 510)
// <= 255, never above it: it passes every lane the exact bound passes.
MRT_INLINE int mrt_may_hold_colour(mrt_vuchar hi, mrt_vuchar lo, mrt_colour_bound b) {
  mrt_vuchar spread = hi - lo;
  mrt_vuchar v_floor = max(lo, (mrt_vuchar)((uchar)b.v_min));
  mrt_vuchar need = mul_hi(v_floor, (mrt_vuchar)((uchar)((256 * b.k) / 510)));
  need = max(need, (mrt_vuchar)((uchar)b.d_min));
  return mrt_any_vuchar(MRT_AS_VUCHAR((hi >= (mrt_vuchar)((uchar)b.v_min)) & (spread >= need)));
}

// The same bound after white balance gains between g_min and g_max, in
// units of 1 / MRT_WB_ONE: each balanced channel lies in [(lo g_min + half)
// >> shift, (hi g_max + half) >> shift] (then clipped at 255), so V <= the
// upper end, V > lo g_min / one - 1/2 and max - min < (hi g_max - lo g_min)
// / one + 1. The products stay below 2^28.
MRT_INLINE int mrt_may_hold_balanced_colour(mrt_vuchar hi, mrt_vuchar lo, mrt_colour_bound b, int g_min,
                                            int g_max) {
  mrt_vint h = MRT_CONVERT(int)(hi) * g_max, l = MRT_CONVERT(int)(lo) * g_min;
  mrt_vint spread_scaled = h - l + MRT_WB_ONE;  // > (max - min) one
  mrt_vint v_floor = max(l - MRT_WB_ONE / 2, (mrt_vint)(b.v_min * MRT_WB_ONE));
  v_floor = min(v_floor, (mrt_vint)(255 * MRT_WB_ONE));
  return mrt_any((h + MRT_WB_ONE / 2 >= b.v_min * MRT_WB_ONE) & (spread_scaled >= b.d_min * MRT_WB_ONE) &
                 (510 * spread_scaled >= v_floor * b.k));
}

// The pre-test for a region's gains wb (the plain byte test without gains).
MRT_INLINE int mrt_may_hold_colour_wb(mrt_vuchar hi, mrt_vuchar lo, mrt_colour_bound b, uint wb) {
  if (wb == MRT_WB_IDENTITY) return mrt_may_hold_colour(hi, lo, b);
  int g0 = mrt_wb_gain(wb, 0), g1 = mrt_wb_gain(wb, 1), g2 = mrt_wb_gain(wb, 2);
  return mrt_may_hold_balanced_colour(hi, lo, b, mrt_min(g0, mrt_min(g1, g2)), mrt_max(g0, mrt_max(g1, g2)));
}

MRT_INLINE int mrt_window_may_hold_colour(mrt_window w, mrt_colour_bound b, uint wb) {
  mrt_vuchar hi0, lo0, hi1, lo1, hi2, lo2;
  mrt_minmax3(w.ul, w.u, w.ur, &hi0, &lo0);
  mrt_minmax3(w.l, w.c, w.r, &hi1, &lo1);
  mrt_minmax3(w.dl, w.d, w.dr, &hi2, &lo2);
  mrt_minmax3(hi0, hi1, hi2, &hi0, &hi1);
  mrt_minmax3(lo0, lo1, lo2, &lo1, &lo0);
  return mrt_may_hold_colour_wb(hi0, lo0, b, wb);
}

// The mask bits of one row of sites from their window (pre-test first),
// white balanced by the region's gains wb.
MRT_INLINE mrt_vint mrt_segment_sites(mrt_window w, int may, int bayer, int step, int ox0, mrt_vint x,
                                      int y, uint range0_lo, uint range0_hi, uint range1_lo,
                                      uint range1_hi, int num_colors, uint wb) {
  if (!may) return (mrt_vint)(0);
  mrt_vint r, g, b;
  if ((step & 1) == 0)
    mrt_debayer_site_vec(w, bayer, ox0 * step, y, &r, &g, &b);
  else
    mrt_debayer_vec(w, bayer, x, y, &r, &g, &b);
  if (wb != MRT_WB_IDENTITY) {
    r = mrt_apply_gain(r, mrt_wb_gain(wb, 0));
    g = mrt_apply_gain(g, mrt_wb_gain(wb, 1));
    b = mrt_apply_gain(b, mrt_wb_gain(wb, 2));
  }
  mrt_vint bits = mrt_in_range_vec(r, g, b, range0_lo, range0_hi) & 1;
  if (num_colors == 2) bits |= mrt_in_range_vec(r, g, b, range1_lo, range1_hi) & 2;
  return bits;
}

// The rows of one item whose columns lie in the frame (`left`: the item at
// the left edge, its first site's left neighbour mirrored), with plain
// vector loads; whether any of its mask bits is set. Consecutive
// windows share rows, so each mosaic row is loaded and reduced once (step
// 2: the previous bottom row is the next top).
MRT_INLINE int mrt_segment_inner_item(__global const uchar* mosaic, int stride, int height, int bayer,
                                      int step, int ox0, int oy0, int out_width, int out_height,
                                      uint range0_lo, uint range0_hi, uint range1_lo, uint range1_hi,
                                      int num_colors, mrt_colour_bound bound, uint wb, int aligned,
                                      int left, __global uchar* mask) {
  mrt_vint x = (ox0 + MRT_LANES) * step;
  // The first byte the rows' loads read (mrt_row3).
  __global const uchar* col = mosaic + ox0 * step - 1 + left;
  int y = oy0 * step;
  __global const uchar* up = col + mrt_reflect101(y - 1, height) * stride;
  __global const uchar* at = col + y * stride;
  mrt_row_range top = mrt_row_range_at(up, step, left), mid = mrt_row_range_at(at, step, left);
  mrt_vuchar seen = (mrt_vuchar)(0);
  int rows = mrt_min(MRT_PIXEL_ROWS, out_height - oy0);
  __global uchar* dst = mask + oy0 * out_width + ox0;
  for (int j = 0; j < rows; ++j, dst += out_width) {
    y = (oy0 + j) * step;
    if (j > 0 && step == 2) {
      at = col + y * stride;
      mid = mrt_row_range_at(at, step, left);
    }
    __global const uchar* dn = y + 1 < height ? at + stride : col + mrt_reflect101(y + 1, height) * stride;
    mrt_row_range bot = mrt_row_range_at(dn, step, left);
    mrt_vuchar hi, lo, unused;
    mrt_minmax3(top.hi, mid.hi, bot.hi, &hi, &unused);
    mrt_minmax3(top.lo, mid.lo, bot.lo, &unused, &lo);
    if (!mrt_may_hold_colour_wb(hi, lo, bound, wb)) {
      mrt_store_vuchar((mrt_vuchar)(0), dst, aligned);
    } else {
      mrt_vuchar bits = MRT_CONVERT(uchar)(mrt_segment_sites(mrt_window_at(up, at, dn, step, left), 1, bayer, step,
                                                             ox0, x, y, range0_lo, range0_hi, range1_lo,
                                                             range1_hi, num_colors, wb));
      mrt_store_vuchar(bits, dst, aligned);
      seen |= bits;
    }
    // Step 2: rows y - 1, y, y + 1, then y + 1, y + 2, y + 3.
    // Step 1: rows y - 1, y, y + 1, then y, y + 1, y + 2.
    if (step == 2) {
      top = bot;
      up = dn;
    } else {
      top = mid;
      mid = bot;
      up = at;
      at = dn;
    }
  }
  return mrt_any_vuchar(seen);
}

// Launch: 2-D, local (MRT_PIXEL_LX, MRT_PIXEL_LY), global covering
// (ceil(out_width / MRT_PIXEL_VEC), ceil(out_height / MRT_PIXEL_ROWS)) rounded
// up to it; out_width = width / step. Item (i, j) writes sites
// i * MRT_PIXEL_VEC ... of rows j * MRT_PIXEL_ROWS ..., and, unless flags is
// NULL, flags[j * mrt_block_cols(out_width) + i] = whether any of them is set
// (the block map that lets sobel_edges skip empty blocks). Every item reads
// the wb_gains entry of the region of its first site (wb_cols x wb_rows
// regions of wb_region_width x wb_region_height px; one entry of gains 1
// turns white balance off).
__kernel __attribute__((reqd_work_group_size(MRT_PIXEL_LX, MRT_PIXEL_LY, 1)))
void segment_colors(__global const uchar* mosaic, int stride, int width, int height, int bayer,
                    int step, int out_width, int out_height, uint range0_lo, uint range0_hi,
                    uint range1_lo, uint range1_hi, int num_colors, __global const uint* wb_gains,
                    int wb_cols, int wb_rows, int wb_region_width, int wb_region_height,
                    __global uchar* mask, __global uchar* flags) {
  int ox0 = get_global_id(0) * MRT_PIXEL_VEC;
  int oy0 = get_global_id(1) * MRT_PIXEL_ROWS;
  if (ox0 >= out_width || oy0 >= out_height) return;
  int aligned = out_width % MRT_PIXEL_VEC == 0;
  mrt_vint x = (ox0 + MRT_LANES) * step;
  mrt_colour_bound bound = mrt_colour_bound_of(range0_lo, range1_lo, num_colors);
  int x0 = ox0 * step;
  uint wb = mrt_region_gains(wb_gains, wb_cols, wb_rows, wb_region_width, wb_region_height, x0, oy0 * step);
  int any_set;
  if ((step == 1 || step == 2) && ox0 + MRT_PIXEL_VEC <= out_width &&
      x0 + (MRT_PIXEL_VEC - 1) * step + 1 < width) {
    // All items but those at a right frame edge that ends mid-vector;
    // literal step, colour count and left edge, so each call is compiled
    // for its own.
#define MRT_INNER_ITEM(step_, colors_, left_)                                                              \
  mrt_segment_inner_item(mosaic, stride, height, bayer, step_, ox0, oy0, out_width, out_height, range0_lo, \
                         range0_hi, range1_lo, range1_hi, colors_, bound, wb, aligned, left_, mask)
#define MRT_INNER_ITEM_OF_STEP(left_)                                               \
  (step == 2 && num_colors == 1 ? MRT_INNER_ITEM(2, 1, left_)                       \
                                : (step == 2 ? MRT_INNER_ITEM(2, 2, left_) : MRT_INNER_ITEM(1, num_colors, left_)))
    any_set = x0 == 0 ? MRT_INNER_ITEM_OF_STEP(1) : MRT_INNER_ITEM_OF_STEP(0);
#undef MRT_INNER_ITEM_OF_STEP
#undef MRT_INNER_ITEM
  } else {
    mrt_vint seen = (mrt_vint)(0);
    for (int j = 0; j < MRT_PIXEL_ROWS; ++j) {
      int oy = oy0 + j;
      if (oy >= out_height) break;
      int y = oy * step;
      mrt_window w = mrt_load_window(mosaic, stride, width, height, step, ox0, out_width, y);
      int may = mrt_window_may_hold_colour(w, bound, wb);
      mrt_vint bits = mrt_segment_sites(w, may, bayer, step, ox0, x, y, range0_lo, range0_hi, range1_lo,
                                        range1_hi, num_colors, wb);
      // Lanes past out_width hold no site (their debayer used the wrong
      // colours): only stored lanes count for the block map.
      seen |= bits & (ox0 + MRT_LANES < out_width);
      mrt_store_vuchar_row(MRT_CONVERT(uchar)(bits), mask + oy * out_width + ox0, out_width - ox0, aligned);
    }
    any_set = mrt_any(seen);
  }
  if (flags) flags[get_global_id(1) * mrt_block_cols(out_width) + get_global_id(0)] = (uchar)any_set;
}

// Debug and test view of the same debayer: RGB (w = 0) per full-res pixel.
// Same launch as segment_colors with step 1.
__kernel __attribute__((reqd_work_group_size(MRT_PIXEL_LX, MRT_PIXEL_LY, 1)))
void debayer_rgb(__global const uchar* mosaic, int stride, int width, int height, int bayer,
                 __global uchar4* rgb) {
  int x0 = get_global_id(0) * MRT_PIXEL_VEC;
  int y0 = get_global_id(1) * MRT_PIXEL_ROWS;
  if (x0 >= width || y0 >= height) return;
  int n = mrt_min(MRT_PIXEL_VEC, width - x0);
  for (int y = y0; y < mrt_min(y0 + MRT_PIXEL_ROWS, height); ++y) {
    mrt_window w = mrt_load_window(mosaic, stride, width, height, 1, x0, width, y);
    mrt_vint r, g, b;
    mrt_debayer_vec(w, bayer, x0 + MRT_LANES, y, &r, &g, &b);
    uchar tr[MRT_PIXEL_VEC], tg[MRT_PIXEL_VEC], tb[MRT_PIXEL_VEC];
    MRT_VSTORE(MRT_CONVERT(uchar)(r), 0, tr);
    MRT_VSTORE(MRT_CONVERT(uchar)(g), 0, tg);
    MRT_VSTORE(MRT_CONVERT(uchar)(b), 0, tb);
    for (int i = 0; i < n; ++i) rgb[y * width + x0 + i] = (uchar4)(tr[i], tg[i], tb[i], (uchar)0);
  }
}

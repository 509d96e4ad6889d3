// The streaming form of the pipeline, for Intel FPGAs (aoc defines
// INTELFPGA_CL) and, emulated over plain buffers, for PoCL
// (MRT_STREAM_EMULATE), where tests hold it to the NDRange form bit for bit.
//
// Single work-item kernels read the mosaic once, in raster order, one pixel
// per loop iteration, and pass the data on, one value per iteration:
//   stream_read -> stream_segment -> stream_sobel -> stream_csw -> stream_write
//   (mosaic)       (debayer, HSV,    (3x3 Sobel)    (circle      (candidate
//                   mask, 2x down)                   window)      list)
// Each stage keeps the rows its window spans in a line buffer: a shift
// register on the FPGA (one shift per pixel, fully unrolled, so every tap is
// a fixed register and the loop runs at one pixel per clock), a ring buffer
// in the emulated form (a CPU would move the whole register per pixel).
//
// MRT_STREAM_BANDS parallel streams (1, 2 or 4: the reference design's
// configurations with 4, 2 or 1 cameras per stream) each take a horizontal
// band of the detection grid, with the halo rows that the circle, Sobel and
// debayer windows need around it; bands are independent, so a robot on a
// band seam is seen whole. Throughput: f_max / (frame / streams + 64) frames
// per second (docs/fpga.md).
//
// Sizes aoc must know are -D values (the host computes them,
// src/cl/stream_defines.cpp): MRT_STREAM_WIDTH (mosaic width), _STEP (2: 2x
// downscale), _BANDS, _RADIUS (largest |dx|, |dy| of the circle), _VOTES and
// _OFFSETS (dx0,dy0,dx1,dy1,...: the circle's sample points, as
// detect::circle_offsets makes them for the NDRange form). The defaults below
// only let the file be checked offline.
#if defined(MRT_STREAM_EMULATE) || defined(INTELFPGA_CL)

#ifndef MRT_STREAM_WIDTH
#define MRT_STREAM_WIDTH 64
#endif
#ifndef MRT_STREAM_STEP
#define MRT_STREAM_STEP 2
#endif
#ifndef MRT_STREAM_BANDS
#define MRT_STREAM_BANDS 1
#endif
#ifndef MRT_STREAM_OFFSETS
#define MRT_STREAM_RADIUS 2
#define MRT_STREAM_VOTES 4
#define MRT_STREAM_OFFSETS 2, 0, 0, 2, -2, 0, 0, -2
#endif

#define MRT_STREAM_GRID_WIDTH (MRT_STREAM_WIDTH / MRT_STREAM_STEP)
// Line buffer lengths: a 3x3 window spans two rows and three pixels, the
// circle window 2 R rows and 2 R + 1 pixels.
#define MRT_SEG_TAPS (2 * MRT_STREAM_WIDTH + 3)
#define MRT_SOBEL_TAPS (2 * MRT_STREAM_GRID_WIDTH + 3)
#define MRT_CSW_TAPS (2 * MRT_STREAM_RADIUS * MRT_STREAM_GRID_WIDTH + 2 * MRT_STREAM_RADIUS + 1)

__constant char mrt_stream_offsets[2 * MRT_STREAM_VOTES] = {MRT_STREAM_OFFSETS};

#ifdef MRT_STREAM_EMULATE
// Channels become buffers: each stream is a run of values from index 0.
#define MRT_STREAM(type) __global type* restrict
#define MRT_PUT(chan, band, buf, index, value) ((buf)[index] = (value))
#define MRT_GET(chan, band, buf, index) ((buf)[index])
#define MRT_GET_NB(chan, band, buf, index, ok) ((ok) = true, (buf)[index])
#define MRT_SWI __attribute__((reqd_work_group_size(1, 1, 1)))
// Ring buffer: position k counts from the oldest value (0) to the newest.
#define MRT_SR(type, name, n) \
  type name[n];               \
  int name##_head = 0
#define MRT_SR_PUSH(name, n, v)                                  \
  do {                                                           \
    name[name##_head] = (v);                                     \
    name##_head = name##_head + 1 == (n) ? 0 : name##_head + 1; \
  } while (0)
#define MRT_SR_AT(name, n, k) \
  name[name##_head + (k) < (n) ? name##_head + (k) : name##_head + (k) - (n)]
#else
#define MRT_SWI __attribute__((max_global_work_dim(0)))
// Shift register: aoc maps the unrolled shift to registers and block RAM.
#define MRT_SR(type, name, n) type name[n]
#define MRT_SR_PUSH(name, n, v)                                       \
  do {                                                                \
    _Pragma("unroll") for (int s_ = 0; s_ < (n) - 1; ++s_) name[s_] = name[s_ + 1]; \
    name[(n) - 1] = (v);                                              \
  } while (0)
#define MRT_SR_AT(name, n, k) name[k]
#endif

// The rows of band b (see cl::stream_band, which the host uses to size and
// read the streams): score rows [g0, g1), edge rows [e0, e1), mask rows
// [m0, m1) of the grid, mosaic rows [y0, y1).
typedef struct {
  int g0, g1, e0, e1, m0, m1, y0, y1;
} mrt_stream_band;

MRT_INLINE mrt_stream_band mrt_stream_band_rows(int height, int b) {
  int gh = height / MRT_STREAM_STEP;
  mrt_stream_band s;
  s.g0 = b * gh / MRT_STREAM_BANDS;
  s.g1 = (b + 1) * gh / MRT_STREAM_BANDS;
  s.e0 = mrt_max(0, s.g0 - MRT_STREAM_RADIUS);
  s.e1 = mrt_min(gh, s.g1 + MRT_STREAM_RADIUS);
  s.m0 = mrt_max(0, s.e0 - 1);
  s.m1 = mrt_min(gh, s.e1 + 1);
  s.y0 = mrt_max(0, s.m0 * MRT_STREAM_STEP - 1);
  s.y1 = mrt_min(height, (s.m1 - 1) * MRT_STREAM_STEP + 2);
  return s;
}

// Bilinear debayer of one site from its 3x3 neighbourhood and its colour
// mask bits: the per-site form of segment.cl's (vectorised) debayer; the
// stream tests hold the two equal.
MRT_INLINE uchar mrt_stream_mask_bits(int ul, int u, int ur, int l, int c, int r, int dl, int d,
                                      int dr, int bayer, int x, int y, uint r0lo, uint r0hi,
                                      uint r1lo, uint r1hi, int num_colors) {
  int cross = (l + r + u + d + 2) >> 2;
  int diag = (ul + ur + dl + dr + 2) >> 2;
  int row = (l + r + 1) >> 1;
  int col = (u + d + 1) >> 1;
  int site = mrt_bayer_site(bayer, x, y);
  int red_row = (y & 1) == mrt_bayer_red_site(bayer).y;
  int rv = site == MRT_SITE_RED ? c : (site == MRT_SITE_BLUE ? diag : (red_row ? row : col));
  int gv = site == MRT_SITE_GREEN ? c : cross;
  int bv = site == MRT_SITE_BLUE ? c : (site == MRT_SITE_RED ? diag : (red_row ? col : row));
  uchar bits = (uchar)mrt_rgb_in_range(rv, gv, bv, r0lo, r0hi);
  if (num_colors == 2) bits |= (uchar)(mrt_rgb_in_range(rv, gv, bv, r1lo, r1hi) << 1);
  return bits;
}

// Edge bit of colour bit c from a 3x3 window of mask bytes.
MRT_INLINE int mrt_stream_edge(int ul, int u, int ur, int l, int r, int dl, int d, int dr, int c,
                               int limit, int exact) {
  ul = (ul >> c) & 1, u = (u >> c) & 1, ur = (ur >> c) & 1, l = (l >> c) & 1;
  r = (r >> c) & 1, dl = (dl >> c) & 1, d = (d >> c) & 1, dr = (dr >> c) & 1;
  int gx = (ur + 2 * r + dr) - (ul + 2 * l + dl);
  int gy = (dl + 2 * d + dr) - (ul + 2 * u + ur);
  int m = exact ? gx * gx + gy * gy : mrt_abs(gx) + mrt_abs(gy);
  return m >= limit;
}

// Mosaic rows [y0, y1) of every band, in raster order; the bands advance in
// lockstep, one pixel each per iteration.
MRT_INLINE void mrt_stream_read(__global const uchar* restrict mosaic, int height,
                                MRT_STREAM(uchar) out) {
  int n[MRT_STREAM_BANDS], start[MRT_STREAM_BANDS];
  int longest = 0;
#pragma unroll
  for (int b = 0; b < MRT_STREAM_BANDS; ++b) {
    mrt_stream_band s = mrt_stream_band_rows(height, b);
    n[b] = (s.y1 - s.y0) * MRT_STREAM_WIDTH;
    start[b] = s.y0 * MRT_STREAM_WIDTH;
    longest = mrt_max(longest, n[b]);
  }
  for (int i = 0; i < longest; ++i) {
#pragma unroll
    for (int b = 0; b < MRT_STREAM_BANDS; ++b)
      if (i < n[b])
        MRT_PUT(mrt_ch_mosaic, b, out + b * MRT_STREAM_WIDTH * height, i, mosaic[start[b] + i]);
  }
}

// Debayer, colour mask and downscale of band `band`: mask rows [m0, m1).
// The centre of the 3x3 window trails the newest pixel by a row and a pixel;
// at the frame's edges the window mirrors reflect-101 as segment.cl does.
MRT_INLINE void mrt_stream_segment(int band, int height, int bayer, uint r0lo, uint r0hi,
                                   uint r1lo, uint r1hi, int num_colors, MRT_STREAM(const uchar) in,
                                   MRT_STREAM(uchar) out) {
  const int W = MRT_STREAM_WIDTH;
  mrt_stream_band s = mrt_stream_band_rows(height, band);
  int n_in = (s.y1 - s.y0) * W;
  int first = s.m0 * MRT_STREAM_STEP, last = (s.m1 - 1) * MRT_STREAM_STEP;
  int iterations = (last - s.y0) * W + 2 * W + 1;
  MRT_SR(uchar, win, MRT_SEG_TAPS);
  for (int k = 0; k < MRT_SEG_TAPS; ++k) MRT_SR_PUSH(win, MRT_SEG_TAPS, (uchar)0);
  int cx = 0, cy = s.y0, o = 0;
  for (int i = 0; i < iterations; ++i) {
    uchar px = 0;
    if (i < n_in) px = MRT_GET(mrt_ch_mosaic, band, in, i);
    MRT_SR_PUSH(win, MRT_SEG_TAPS, px);
    if (i > W) {
      int t[3][3];
#pragma unroll
      for (int r = 0; r < 3; ++r)
#pragma unroll
        for (int c = 0; c < 3; ++c) t[r][c] = MRT_SR_AT(win, MRT_SEG_TAPS, r * W + c);
      int ru = cy == 0 ? 2 : 0, rd = cy == height - 1 ? 0 : 2;
      int cl = cx == 0 ? 2 : 0, cr = cx == W - 1 ? 0 : 2;
      uchar bits = mrt_stream_mask_bits(t[ru][cl], t[ru][1], t[ru][cr], t[1][cl], t[1][1], t[1][cr],
                                        t[rd][cl], t[rd][1], t[rd][cr], bayer, cx, cy, r0lo, r0hi,
                                        r1lo, r1hi, num_colors);
      // With the 2x downscale only even sites of even rows are kept.
      int kept = ((cx | cy) & (MRT_STREAM_STEP - 1)) == 0;
      if (cy >= first && cy <= last && kept) {
        MRT_PUT(mrt_ch_mask, band, out, o, bits);
        ++o;
      }
      if (++cx == W) cx = 0, ++cy;
    }
  }
}

// 3x3 Sobel of both colour bits of band `band`: edge rows [e0, e1), borders
// clamped as sobel.cl does.
MRT_INLINE void mrt_stream_sobel(int band, int height, int limit, int exact,
                                 MRT_STREAM(const uchar) in, MRT_STREAM(uchar) out) {
  const int W = MRT_STREAM_GRID_WIDTH;
  const int gh = height / MRT_STREAM_STEP;
  mrt_stream_band s = mrt_stream_band_rows(height, band);
  int n_in = (s.m1 - s.m0) * W;
  int iterations = (s.e1 - 1 - s.m0) * W + 2 * W + 1;
  MRT_SR(uchar, win, MRT_SOBEL_TAPS);
  for (int k = 0; k < MRT_SOBEL_TAPS; ++k) MRT_SR_PUSH(win, MRT_SOBEL_TAPS, (uchar)0);
  int cx = 0, cy = s.m0, o = 0;
  for (int i = 0; i < iterations; ++i) {
    uchar v = 0;
    if (i < n_in) v = MRT_GET(mrt_ch_mask, band, in, i);
    MRT_SR_PUSH(win, MRT_SOBEL_TAPS, v);
    if (i > W) {
      int t[3][3];
#pragma unroll
      for (int r = 0; r < 3; ++r)
#pragma unroll
        for (int c = 0; c < 3; ++c) t[r][c] = MRT_SR_AT(win, MRT_SOBEL_TAPS, r * W + c);
      int ru = cy == 0 ? 1 : 0, rd = cy == gh - 1 ? 1 : 2;
      int cl = cx == 0 ? 1 : 0, cr = cx == W - 1 ? 1 : 2;
      int e = 0;
#pragma unroll
      for (int c = 0; c < 2; ++c)
        e |= mrt_stream_edge(t[ru][cl], t[ru][1], t[ru][cr], t[1][cl], t[1][cr], t[rd][cl], t[rd][1],
                             t[rd][cr], c, limit, exact)
             << c;
      if (cy >= s.e0) {
        MRT_PUT(mrt_ch_edges, band, out, o, (uchar)e);
        ++o;
      }
      if (++cx == W) cx = 0, ++cy;
    }
  }
}

// Circle scanning window of band `band`: score rows [g0, g1), both colours
// (x = colour 0, y = colour 1), samples outside the frame counting 0 as in
// csw.cl. The window's centre trails the newest edge pixel by R rows and R
// pixels; each sample point is a fixed tap of the line buffer.
MRT_INLINE void mrt_stream_csw(int band, int height, MRT_STREAM(const uchar) in,
                               MRT_STREAM(uchar2) out) {
  const int W = MRT_STREAM_GRID_WIDTH, R = MRT_STREAM_RADIUS;
  const int gh = height / MRT_STREAM_STEP;
  mrt_stream_band s = mrt_stream_band_rows(height, band);
  int n_in = (s.e1 - s.e0) * W;
  int lag = R * W + R;
  int iterations = (s.g1 - 1 - s.e0) * W + W + lag;
  MRT_SR(uchar, win, MRT_CSW_TAPS);
  for (int k = 0; k < MRT_CSW_TAPS; ++k) MRT_SR_PUSH(win, MRT_CSW_TAPS, (uchar)0);
  int cx = 0, cy = s.e0, o = 0;
  for (int i = 0; i < iterations; ++i) {
    uchar v = 0;
    if (i < n_in) v = MRT_GET(mrt_ch_edges, band, in, i);
    MRT_SR_PUSH(win, MRT_CSW_TAPS, v);
    if (i >= lag) {
      int n0 = 0, n1 = 0;
#pragma unroll
      for (int k = 0; k < MRT_STREAM_VOTES; ++k) {
        int dx = mrt_stream_offsets[2 * k], dy = mrt_stream_offsets[2 * k + 1];
        int e = MRT_SR_AT(win, MRT_CSW_TAPS, (R + dy) * W + R + dx);
        int inside = (uint)(cx + dx) < (uint)W && (uint)(cy + dy) < (uint)gh;
        n0 += inside & e;
        n1 += inside & (e >> 1);
      }
      if (cy >= s.g0) {
        MRT_PUT(mrt_ch_scores, band, out, o, (uchar2)((uchar)mrt_min(n0, 255), (uchar)mrt_min(n1, 255)));
        ++o;
      }
      if (++cx == W) cx = 0, ++cy;
    }
  }
}

// Candidates of every band: each score >= threshold becomes
// (x | y << 16, score | colour << 8), as compact.cl writes them, into band
// b's list at list + b * capacity; counter[b] ends as the number found
// (beyond capacity too, so the host can tell that a list saturated).
// The bands are polled without blocking: their first scores come after
// different delays (an inner band reads its halo rows first), and a writer
// that waited on one band while another's channel filled up would stall that
// band, then the reader that feeds all bands, and so the whole pipeline.
MRT_INLINE void mrt_stream_write(int height, int num_colors, int threshold, uint capacity,
                                 MRT_STREAM(const uchar2) in, __global uint* restrict counter,
                                 __global uint2* restrict list) {
  const int W = MRT_STREAM_GRID_WIDTH;
  const int slot = W * (height / MRT_STREAM_STEP);
  (void)slot;  // the FPGA form reads channels, not slots
  int n[MRT_STREAM_BANDS], got[MRT_STREAM_BANDS], x[MRT_STREAM_BANDS], y[MRT_STREAM_BANDS];
  uint found[MRT_STREAM_BANDS];
#pragma unroll
  for (int b = 0; b < MRT_STREAM_BANDS; ++b) {
    mrt_stream_band s = mrt_stream_band_rows(height, b);
    n[b] = (s.g1 - s.g0) * W;
    got[b] = 0, x[b] = 0, y[b] = s.g0, found[b] = 0;
  }
  int busy = 1;
  while (busy) {
    busy = 0;
#pragma unroll
    for (int b = 0; b < MRT_STREAM_BANDS; ++b) {
      if (got[b] < n[b]) {
        bool ok = false;
        uchar2 v = MRT_GET_NB(mrt_ch_scores, b, in + b * slot, got[b], ok);
        if (ok) {
          uint at = b * capacity;
          uint xy = (uint)x[b] | ((uint)y[b] << 16);
          if (v.x >= threshold) {
            if (found[b] < capacity) list[at + found[b]] = (uint2)(xy, (uint)v.x);
            ++found[b];
          }
          if (num_colors == 2 && v.y >= threshold) {
            if (found[b] < capacity) list[at + found[b]] = (uint2)(xy, (uint)v.y | (1u << 8));
            ++found[b];
          }
          if (++x[b] == W) x[b] = 0, ++y[b];
          ++got[b];
        }
        busy |= got[b] < n[b];
      }
    }
  }
#pragma unroll
  for (int b = 0; b < MRT_STREAM_BANDS; ++b) counter[b] = found[b];
}

#ifdef MRT_STREAM_EMULATE
// One kernel per stage, launched as a single work-item in pipeline order on
// one in-order queue. Stream buffers hold one slot per band: the mosaic
// ones width x height bytes, the grid ones a grid's worth of values.
__kernel MRT_SWI void stream_read(__global const uchar* restrict mosaic, int height,
                                  __global uchar* restrict out) {
  mrt_stream_read(mosaic, height, out);
}

__kernel MRT_SWI void stream_segment(int band, int height, int bayer, uint r0lo, uint r0hi,
                                     uint r1lo, uint r1hi, int num_colors,
                                     __global const uchar* restrict in, __global uchar* restrict out) {
  int grid = MRT_STREAM_GRID_WIDTH * (height / MRT_STREAM_STEP);
  mrt_stream_segment(band, height, bayer, r0lo, r0hi, r1lo, r1hi, num_colors,
                     in + band * MRT_STREAM_WIDTH * height, out + band * grid);
}

__kernel MRT_SWI void stream_sobel(int band, int height, int threshold, int exact,
                                   __global const uchar* restrict in, __global uchar* restrict out) {
  int grid = MRT_STREAM_GRID_WIDTH * (height / MRT_STREAM_STEP);
  mrt_stream_sobel(band, height, mrt_sobel_limit(threshold, exact), exact, in + band * grid,
                   out + band * grid);
}

__kernel MRT_SWI void stream_csw(int band, int height, __global const uchar* restrict in,
                                 __global uchar2* restrict out) {
  int grid = MRT_STREAM_GRID_WIDTH * (height / MRT_STREAM_STEP);
  mrt_stream_csw(band, height, in + band * grid, out + band * grid);
}

__kernel MRT_SWI void stream_write(int height, int num_colors, int threshold, uint capacity,
                                   __global const uchar2* restrict in, __global uint* restrict counter,
                                   __global uint2* restrict list) {
  mrt_stream_write(height, num_colors, threshold, capacity, in, counter, list);
}

#else  // INTELFPGA_CL: the stages in between run free (autorun), one copy per band

// The host launches the two ends per frame, each on its own queue. The
// reader sends the frame's parameters down every band ahead of its pixels.
__kernel MRT_SWI void stream_read(__global const uchar* restrict mosaic, int height, int bayer,
                                  uint r0lo, uint r0hi, uint r1lo, uint r1hi, int num_colors,
                                  int sobel_threshold, int sobel_exact) {
#pragma unroll
  for (int b = 0; b < MRT_STREAM_BANDS; ++b) {
    MRT_PUT(mrt_ch_seg_params, b, 0, 0, (uint)height);
    MRT_PUT(mrt_ch_seg_params, b, 0, 0, (uint)bayer | ((uint)num_colors << 8));
    MRT_PUT(mrt_ch_seg_params, b, 0, 0, r0lo);
    MRT_PUT(mrt_ch_seg_params, b, 0, 0, r0hi);
    MRT_PUT(mrt_ch_seg_params, b, 0, 0, r1lo);
    MRT_PUT(mrt_ch_seg_params, b, 0, 0, r1hi);
    MRT_PUT(mrt_ch_seg_params, b, 0, 0,
            (uint)mrt_sobel_limit(sobel_threshold, sobel_exact) | ((uint)sobel_exact << 16));
  }
  mrt_stream_read(mosaic, height, 0);
}

__attribute__((autorun)) __attribute__((num_compute_units(MRT_STREAM_BANDS))) __kernel MRT_SWI
void stream_segment(void) {
  const int band = get_compute_id(0);
  while (1) {
    int height = (int)MRT_GET(mrt_ch_seg_params, band, 0, 0);
    uint colours = MRT_GET(mrt_ch_seg_params, band, 0, 0);
    uint r0lo = MRT_GET(mrt_ch_seg_params, band, 0, 0), r0hi = MRT_GET(mrt_ch_seg_params, band, 0, 0);
    uint r1lo = MRT_GET(mrt_ch_seg_params, band, 0, 0), r1hi = MRT_GET(mrt_ch_seg_params, band, 0, 0);
    uint sobel = MRT_GET(mrt_ch_seg_params, band, 0, 0);
    MRT_PUT(mrt_ch_sobel_params, band, 0, 0, (uint)height);
    MRT_PUT(mrt_ch_sobel_params, band, 0, 0, sobel);
    mrt_stream_segment(band, height, (int)(colours & 0xffu), r0lo, r0hi, r1lo, r1hi,
                       (int)(colours >> 8), 0, 0);
  }
}

__attribute__((autorun)) __attribute__((num_compute_units(MRT_STREAM_BANDS))) __kernel MRT_SWI
void stream_sobel(void) {
  const int band = get_compute_id(0);
  while (1) {
    int height = (int)MRT_GET(mrt_ch_sobel_params, band, 0, 0);
    uint sobel = MRT_GET(mrt_ch_sobel_params, band, 0, 0);
    MRT_PUT(mrt_ch_csw_params, band, 0, 0, (uint)height);
    mrt_stream_sobel(band, height, (int)(sobel & 0xffffu), (int)(sobel >> 16), 0, 0);
  }
}

__attribute__((autorun)) __attribute__((num_compute_units(MRT_STREAM_BANDS))) __kernel MRT_SWI
void stream_csw(void) {
  const int band = get_compute_id(0);
  while (1) {
    int height = (int)MRT_GET(mrt_ch_csw_params, band, 0, 0);
    mrt_stream_csw(band, height, 0, 0);
  }
}

__kernel MRT_SWI void stream_write(int height, int num_colors, int threshold, uint capacity,
                                   __global uint* restrict counter, __global uint2* restrict list) {
  mrt_stream_write(height, num_colors, threshold, capacity, 0, counter, list);
}
#endif

#endif  // MRT_STREAM_EMULATE || INTELFPGA_CL

// First file of the mrt program: tuning defaults and helpers shared by the
// kernels that follow. The host always passes every MRT_* tuning macro with
// -D (src/cl/device_tuning.hpp); the defaults below only let a file be
// checked offline on its own (clang -include kernels/prelude.cl).
//
// Portable OpenCL C 1.2: no double, no printf, no OpenCL 2.0 features, so the
// same source builds for GPUs, PoCL CPUs and Intel FPGAs.

#ifndef MRT_PIXEL_LX
#define MRT_PIXEL_LX 64
#endif
#ifndef MRT_PIXEL_LY
#define MRT_PIXEL_LY 4
#endif
// Pixels per work-item of the per-pixel kernels (segment, sobel, csw, and
// debayer_rgb): each item computes runs of MRT_PIXEL_VEC neighbours (4, 8 or
// 16) in MRT_PIXEL_ROWS consecutive rows with explicit vector types, so the
// kernels are SIMD on CPUs whatever PoCL's work-group vectoriser makes of
// them, and per-item costs (offset table, row window) are shared by rows.
#ifndef MRT_PIXEL_VEC
#define MRT_PIXEL_VEC 8
#endif
#ifndef MRT_PIXEL_ROWS
#define MRT_PIXEL_ROWS 2
#endif
#ifndef MRT_CHT_TILE_X
#define MRT_CHT_TILE_X 64
#endif
#ifndef MRT_CHT_TILE_Y
#define MRT_CHT_TILE_Y 16
#endif
#ifndef MRT_CHT_LOCAL
#define MRT_CHT_LOCAL 256
#endif
#ifndef MRT_COMPACT_LOCAL
#define MRT_COMPACT_LOCAL 256
#endif

// Helpers are forced inline: a call left in a kernel body keeps PoCL from
// vectorising the work-item loop around it (FPGA and GPU compilers inline
// anyway).
#if defined(__clang__)
#define MRT_INLINE static inline __attribute__((always_inline))
#else
#define MRT_INLINE static inline
#endif

// Integer min/max/clamp/abs as plain selects. PoCL 3.1 implements the
// builtins as library calls that LLVM cannot vectorise, which leaves a whole
// work-group running one lane at a time.
MRT_INLINE int mrt_min(int a, int b) { return a < b ? a : b; }
MRT_INLINE int mrt_max(int a, int b) { return a > b ? a : b; }
MRT_INLINE uint mrt_minu(uint a, uint b) { return a < b ? a : b; }
MRT_INLINE int mrt_clamp(int v, int lo, int hi) { return v < lo ? lo : (v > hi ? hi : v); }
MRT_INLINE int mrt_abs(int v) { return v < 0 ? -v : v; }

// Vector types and loads of MRT_PIXEL_VEC lanes: MRT_V(uchar) is uchar16 for
// 16 pixels per item, MRT_VLOAD vload16 and so on.
#define MRT_CAT_(a, b) a##b
#define MRT_CAT(a, b) MRT_CAT_(a, b)
#define MRT_V(type) MRT_CAT(type, MRT_PIXEL_VEC)
#define MRT_VLOAD MRT_CAT(vload, MRT_PIXEL_VEC)
#define MRT_VSTORE MRT_CAT(vstore, MRT_PIXEL_VEC)
#define MRT_CONVERT(type) MRT_CAT(convert_, MRT_V(type))
// Lane numbers 0 .. MRT_PIXEL_VEC - 1.
#if MRT_PIXEL_VEC == 4
#define MRT_LANES ((int4)(0, 1, 2, 3))
#elif MRT_PIXEL_VEC == 8
#define MRT_LANES ((int8)(0, 1, 2, 3, 4, 5, 6, 7))
#elif MRT_PIXEL_VEC == 16
#define MRT_LANES ((int16)(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15))
#else
#error "MRT_PIXEL_VEC must be 4, 8 or 16"
#endif
typedef MRT_V(uchar) mrt_vuchar;
typedef MRT_V(char) mrt_vchar;
typedef MRT_V(int) mrt_vint;
#define MRT_AS_VUCHAR MRT_CAT(as_, MRT_V(uchar))
#define MRT_AS_VCHAR MRT_CAT(as_, MRT_V(char))

// Unaligned vector loads and stores of global bytes. vloadN / vstoreN are
// portable, but PoCL 3.1 builds them from single bytes and LLVM then keeps
// only the bytes a kernel uses (a .even swizzle turns one 16-byte load into
// eight 2-byte ones). Devices that access unaligned vectors natively (CPUs)
// get MRT_UNALIGNED_VECTORS=1 from the host and a plain vector access
// through a byte-aligned vector type (clang's typedef alignment) instead.
#ifndef MRT_UNALIGNED_VECTORS
#define MRT_UNALIGNED_VECTORS 0
#endif
#if MRT_UNALIGNED_VECTORS && defined(__clang__)
typedef mrt_vuchar mrt_vuchar_unaligned __attribute__((aligned(1)));
MRT_INLINE mrt_vuchar mrt_vload(__global const uchar* p) {
  return *(__global const mrt_vuchar_unaligned*)p;
}
MRT_INLINE void mrt_vstore(mrt_vuchar v, __global uchar* p) { *(__global mrt_vuchar_unaligned*)p = v; }
#else
MRT_INLINE mrt_vuchar mrt_vload(__global const uchar* p) { return MRT_VLOAD(0, p); }
MRT_INLINE void mrt_vstore(mrt_vuchar v, __global uchar* p) { MRT_VSTORE(v, 0, p); }
#endif

// Stores a vector of bytes at p; aligned != 0 promises that p is vector
// aligned, which allows a plain vector store everywhere: buffers start at
// CL_DEVICE_MEM_BASE_ADDR_ALIGN (>= 128 bytes), so a row pitch that is a
// multiple of MRT_PIXEL_VEC keeps every item's run aligned.
MRT_INLINE void mrt_store_vuchar(mrt_vuchar v, __global uchar* p, int aligned) {
  if (aligned)
    *(__global mrt_vuchar*)p = v;
  else
    mrt_vstore(v, p);
}

// Stores the first n (<= MRT_PIXEL_VEC) bytes of v at p: whole vectors where
// the row has room, byte by byte for the tail of a row that ends mid-vector.
MRT_INLINE void mrt_store_vuchar_row(mrt_vuchar v, __global uchar* p, int n, int aligned) {
  if (n >= MRT_PIXEL_VEC) {
    mrt_store_vuchar(v, p, aligned);
  } else {
    uchar t[MRT_PIXEL_VEC];
    MRT_VSTORE(v, 0, t);
    for (int i = 0; i < n; ++i) p[i] = t[i];
  }
}

// Whether any byte of v is non-zero (the any() builtin is a library call on
// PoCL 3.1 and takes signed vectors only).
MRT_INLINE int mrt_any_vuchar(mrt_vuchar v) {
#if MRT_PIXEL_VEC == 16
  ulong2 a = as_ulong2(v);
  return (a.x | a.y) != 0ul;
#elif MRT_PIXEL_VEC == 8
  return as_ulong(v) != 0ul;
#else
  return as_uint(v) != 0u;
#endif
}

// Bayer site colours.
#define MRT_SITE_RED 0
#define MRT_SITE_GREEN 1
#define MRT_SITE_BLUE 2

// Where the red site sits in the 2x2 Bayer cell, by mrt_bayer value
// (GRBG = 0, RGGB = 1, BGGR = 2, GBRG = 3). Blue is always diagonal to red,
// so this one position describes the whole pattern.
MRT_INLINE int2 mrt_bayer_red_site(int bayer) {
  int rx = (bayer == 0 || bayer == 2) ? 1 : 0;
  int ry = (bayer == 2 || bayer == 3) ? 1 : 0;
  return (int2)(rx, ry);
}

// Selects, not branches, here and in the debayer: a branchy body becomes a
// switch that keeps PoCL from vectorising the work-group.
MRT_INLINE int mrt_bayer_site(int bayer, int x, int y) {
  int2 red = mrt_bayer_red_site(bayer);
  int off_x = (x & 1) != red.x;
  int off_y = (y & 1) != red.y;
  return (off_x == off_y) ? (off_x ? MRT_SITE_BLUE : MRT_SITE_RED) : MRT_SITE_GREEN;
}

// Mirror without repeating the edge sample (OpenCV's BORDER_REFLECT_101):
// -1 -> 1, n -> n - 2. For offsets of one pixel this keeps the parity of the
// index, so a mirrored neighbour has the Bayer colour the debayer expects.
MRT_INLINE int mrt_reflect101(int i, int n) {
  return i < 0 ? -i : (i >= n ? 2 * n - 2 - i : i);
}

// round(num / den) >= k, rounding halves up, for num >= 0, den > 0, without
// dividing: floor((2 num + den) / (2 den)) >= k <=> 2 num + den >= 2 den k.
// Division is slow on CPUs' vector units and costly on FPGAs.
MRT_INLINE int mrt_round_ratio_at_least(int num, int den, int k) {
  return 2 * num + den >= 2 * den * k;
}

// An HSV range packed as lo = h | s << 8 | v << 16 (hi likewise), in
// OpenCV's 8-bit convention: H 0..179 (degrees / 2), S, V 0..255. A hue
// range with h_lo > h_hi wraps through 0. The colour is given as RGB and HSV
// is never materialised: with V = max, d = max - min,
//   S = round(255 d / V)          (0 when V = 0),
//   H = round(30 n / d) mod 180   (0 when d = 0),
// where n in [0, 6 d) is the hue sextant numerator (see mrt_hue_numerator),
// each comparison is made on the rounded ratio by cross-multiplying.
MRT_INLINE int mrt_hue_numerator(int r, int g, int b, int v, int d) {
  // Ties between channels pick red, then green, as OpenCV does.
  if (v == r) return (g >= b) ? g - b : g - b + 6 * d;
  if (v == g) return b - r + 2 * d;
  return r - g + 4 * d;
}

// H >= k for k in 0..180, H as above (raw value 180 wraps to 0).
MRT_INLINE int mrt_hue_at_least(int n, int d, int k) {
  if (k <= 0) return 1;
  if (d == 0) return 0;
  // raw >= k and raw != 180 (raw = 180 means H = 0)
  return mrt_round_ratio_at_least(30 * n, d, k) && !mrt_round_ratio_at_least(30 * n, d, 180);
}

MRT_INLINE int mrt_rgb_in_range(int r, int g, int b, uint lo, uint hi) {
  int v = mrt_max(r, mrt_max(g, b));
  int d = v - mrt_min(r, mrt_min(g, b));
  int h_lo = (int)(lo & 0xffu), s_lo = (int)((lo >> 8) & 0xffu), v_lo = (int)((lo >> 16) & 0xffu);
  int h_hi = (int)(hi & 0xffu), s_hi = (int)((hi >> 8) & 0xffu), v_hi = (int)((hi >> 16) & 0xffu);

  int v_ok = v >= v_lo && v <= v_hi;
  // S >= k: S = 0 when V = 0, so only k = 0 passes there.
  int s_ge_lo = (v == 0) ? (s_lo == 0) : mrt_round_ratio_at_least(255 * d, v, s_lo);
  int s_gt_hi = (v == 0) ? 0 : mrt_round_ratio_at_least(255 * d, v, s_hi + 1);
  int s_ok = s_ge_lo && !s_gt_hi;

  int n = mrt_hue_numerator(r, g, b, v, d);
  int h_ge_lo = mrt_hue_at_least(n, d, h_lo);
  int h_le_hi = !mrt_hue_at_least(n, d, h_hi + 1);
  int h_ok = (h_lo <= h_hi) ? (h_ge_lo && h_le_hi) : (h_ge_lo || h_le_hi);
  return v_ok && s_ok && h_ok;
}

// The gradient of the 1/8-normalised Sobel is compared without dividing or
// taking a root, so that host references can match it bit for bit:
// (|Gx| + |Gy|) / 8 >= t <=> |Gx| + |Gy| >= 8 t, sqrt(Gx^2 + Gy^2) / 8 >= t
// <=> Gx^2 + Gy^2 >= 64 t^2. A set bit stands for a 255 pixel, so
// Gx = 255 gx with gx = the bit plane's gradient, |gx| <= 4: the test becomes
// |gx| + |gy| >= the least s with 255 s >= 8 t (s <= 8), or gx^2 + gy^2 >=
// the least q with 65025 q >= 64 t^2 (q <= 32), worked out once per item.
MRT_INLINE int mrt_sobel_limit(int threshold, int exact) {
  int rhs = exact ? 64 * threshold * threshold : 8 * threshold;
  uint unit = exact ? 65025u : 255u;
  int most = exact ? 32 : 8;
  if (rhs <= 0) return 0;
  uint q = ((uint)rhs + unit - 1u) / unit;
  return q > (uint)most ? most + 1 : (int)q;
}

// Block maps: one byte per work-item block of the per-pixel kernels
// (MRT_PIXEL_VEC x MRT_PIXEL_ROWS pixels), non-zero where the block's output
// has a set pixel. The next kernel skips every block whose inputs are all
// in empty blocks: robots cover a few per cent of an arena frame.
//
// A kernel's own output map is also its input: on entry it says which blocks
// of the output buffer may still hold set pixels from the previous launch
// (any non-zero value, e.g. a fresh buffer filled with 1, means "maybe").
// Blocks that were all 0 and stay so are not written again, so the empty
// floor costs no stores frame after frame, and every output stays whole.
MRT_INLINE int mrt_block_cols(int width) { return (width + MRT_PIXEL_VEC - 1) / MRT_PIXEL_VEC; }
MRT_INLINE int mrt_block_rows(int height) { return (height + MRT_PIXEL_ROWS - 1) / MRT_PIXEL_ROWS; }

// Whether any block of the map (for a width x height image) that holds a
// pixel within `reach` of block (bx, by) is set.
MRT_INLINE int mrt_blocks_near(__global const uchar* flags, int width, int height, int bx, int by,
                               int reach) {
  int cols = mrt_block_cols(width), rows = mrt_block_rows(height);
  int x0 = mrt_max(bx * MRT_PIXEL_VEC - reach, 0) / MRT_PIXEL_VEC;
  int x1 = mrt_min((bx + 1) * MRT_PIXEL_VEC - 1 + reach, width - 1) / MRT_PIXEL_VEC;
  int y0 = mrt_max(by * MRT_PIXEL_ROWS - reach, 0) / MRT_PIXEL_ROWS;
  int y1 = mrt_min((by + 1) * MRT_PIXEL_ROWS - 1 + reach, height - 1) / MRT_PIXEL_ROWS;
  uchar any = 0;
  for (int y = y0; y <= y1 && y < rows; ++y)
    for (int x = x0; x <= x1 && x < cols; ++x) any |= flags[y * cols + x];
  return any != 0;
}

// Whether block `block` of a map may hold set pixels (no map: always).
MRT_INLINE int mrt_block_dirty(__global const uchar* flags, int block) {
  return flags ? flags[block] != 0 : 1;
}

// Sum of the lanes of v (each 0 or 1 here), whatever the byte order.
MRT_INLINE uint mrt_sum_lanes(mrt_vuchar v) {
#if MRT_PIXEL_VEC == 16
  ushort8 a = as_ushort8(v);
  ushort8 b = (a & (ushort)0xff) + (a >> (ushort)8);
  uint4 c = as_uint4(b);
  uint4 d = (c & 0xffffu) + (c >> 16);
  return d.x + d.y + d.z + d.w;
#elif MRT_PIXEL_VEC == 8
  ushort4 a = as_ushort4(v);
  ushort4 b = (a & (ushort)0xff) + (a >> (ushort)8);
  uint2 c = as_uint2(b);
  uint2 d = (c & 0xffffu) + (c >> 16);
  return d.x + d.y;
#else
  ushort2 a = as_ushort2(v);
  ushort2 b = (a & (ushort)0xff) + (a >> (ushort)8);
  uint c = as_uint(b);
  return (c & 0xffffu) + (c >> 16);
#endif
}

// 1 in the lanes whose score passes: s >= threshold for any int threshold.
MRT_INLINE mrt_vuchar mrt_passes(mrt_vuchar s, int threshold) {
  if (threshold <= 0) return (mrt_vuchar)(1);
  if (threshold > 255) return (mrt_vuchar)(0);
  return MRT_AS_VUCHAR(s >= (mrt_vuchar)((uchar)threshold)) & (uchar)1;
}

// Reserves `mine` list entries for each of the n items of a work-group with
// ONE global atomic for the group (per-item atomics are very slow on CPUs),
// and returns the item's first entry. Every item of the group must call it
// (barriers). The counts are scanned in `scan` (n entries):
// - MRT_SERIAL_SCAN=1 (CPUs): by the group's first item alone, between two
//   barriers. PoCL runs a work-group as loops over its items, one loop per
//   stretch between barriers, and keeps what lives across a barrier in
//   per-item arrays: the 11 barriers of the parallel scan cost more than
//   its n additions.
// - otherwise (GPUs, FPGAs): an inclusive Hillis-Steele scan, log2(n) steps.
#ifndef MRT_SERIAL_SCAN
#define MRT_SERIAL_SCAN 0
#endif
MRT_INLINE uint mrt_group_reserve(__local uint* scan, __local uint* base, int lid, int n, uint mine,
                                  __global uint* counter) {
  scan[lid] = mine;
  barrier(CLK_LOCAL_MEM_FENCE);
#if MRT_SERIAL_SCAN
  if (lid == 0) {
    uint run = 0u;
    for (int i = 0; i < n; ++i) {
      uint m = scan[i];
      scan[i] = run;  // exclusive: the entries before item i
      run += m;
    }
    *base = run ? atomic_add(counter, run) : 0u;
  }
  barrier(CLK_LOCAL_MEM_FENCE);
  return *base + scan[lid];
#else
  for (int off = 1; off < n; off <<= 1) {
    uint add = lid >= off ? scan[lid - off] : 0u;
    barrier(CLK_LOCAL_MEM_FENCE);
    scan[lid] += add;
    barrier(CLK_LOCAL_MEM_FENCE);
  }
  if (lid == n - 1) {
    uint group_total = scan[lid];
    *base = group_total ? atomic_add(counter, group_total) : 0u;
  }
  barrier(CLK_LOCAL_MEM_FENCE);
  return *base + scan[lid] - mine;
#endif
}

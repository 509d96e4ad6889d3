// Pipeline step 6, circle scanning window: for every pixel, how many of the
// n sample points of the circle around it are edge pixels. Blocks with no
// edge within `reach` (the largest |offset| component) are skipped through
// sobel_edges' block map, so the cost follows the area robots cover.
//
// Each work-item counts for MRT_PIXEL_VEC consecutive pixels of
// MRT_PIXEL_ROWS rows: per sample point one vector load of the edge row for
// each of its rows, lane-wise counts per colour in uchar vectors (explicit
// SIMD, see segment.cl). The row loops are unrolled so that the per-row
// counts stay in registers (PoCL 3.1 does not unroll them by itself).

// a + b per lane, saturated at 255.
MRT_INLINE mrt_vuchar mrt_add_sat_vuchar(mrt_vuchar a, mrt_vuchar b) {
  mrt_vuchar s = a + b;
  return s < a ? (mrt_vuchar)(255) : s;
}

// Launch: 2-D, local (MRT_PIXEL_LX, MRT_PIXEL_LY), global covering
// (ceil(width / MRT_PIXEL_VEC), ceil(height / MRT_PIXEL_ROWS)) rounded up to
// it. num_colors score planes are written (scores = min(count, 255)).
// edge_flags may be NULL (no skipping). score_flags (may be NULL) is the
// scores' own block map, in and out as in prelude.cl: blocks whose scores
// were and stay 0 are not stored again. Unless counter is NULL, the kernel
// also does compact_candidates' job on its scores (same entries, counter
// and capacity semantics; counter zeroed beforehand), one atomic per group.
__kernel __attribute__((reqd_work_group_size(MRT_PIXEL_LX, MRT_PIXEL_LY, 1)))
void csw_votes(__global const uchar* edges, int width, int height, __constant short2* offsets,
               int n_points, int num_colors, __global uchar* scores, __global const uchar* edge_flags,
               __global uchar* score_flags, int reach, int threshold, uint capacity,
               __global uint* counter, __global uint2* list) {
  __local uint scan[MRT_PIXEL_LX * MRT_PIXEL_LY];
  __local uint base;
  int x0 = get_global_id(0) * MRT_PIXEL_VEC;
  int y0 = get_global_id(1) * MRT_PIXEL_ROWS;
  // No early return: with a list every item of the group meets the
  // barriers of the reservation below.
  int inside = x0 < width && y0 < height;
  int plane = width * height;
  int aligned = width % MRT_PIXEL_VEC == 0;
  // No edge within the circle's reach of the block: every score is 0.
  int active = inside && !(edge_flags && !mrt_blocks_near(edge_flags, width, height, get_global_id(0),
                                                          get_global_id(1), reach));
  mrt_vuchar total0[MRT_PIXEL_ROWS], total1[MRT_PIXEL_ROWS];
  #pragma unroll
  for (int j = 0; j < MRT_PIXEL_ROWS; ++j) total0[j] = total1[j] = (mrt_vuchar)(0);
  // Chunks of at most 127 points, so that the uchar counts cannot wrap
  // (colour 1 is counted in steps of 2: e & 2 saves a shift per sample).
  for (int k0 = 0; active && k0 < n_points; k0 += 127) {
    int k1 = mrt_min(k0 + 127, n_points);
    mrt_vuchar count0[MRT_PIXEL_ROWS], count1[MRT_PIXEL_ROWS];
    #pragma unroll
    for (int j = 0; j < MRT_PIXEL_ROWS; ++j) count0[j] = count1[j] = (mrt_vuchar)(0);
    for (int k = k0; k < k1; ++k) {
      // One decoded point serves all the item's rows.
      short2 o = offsets[k];
      int sx = x0 + o.x;
      int sy0 = y0 + o.y;
      if (sx >= 0 && sx + MRT_PIXEL_VEC <= width && sy0 >= 0 && sy0 + MRT_PIXEL_ROWS <= height) {
        // All sample runs inside the frame: the common case.
        __global const uchar* p = edges + sy0 * width + sx;
        #pragma unroll
        for (int j = 0; j < MRT_PIXEL_ROWS; ++j) {
          mrt_vuchar e = mrt_vload(p + j * width);
          count0[j] += e & (uchar)1;
          count1[j] += e & (uchar)2;
        }
      } else {
        // Near the frame edges: samples outside the frame count 0. A run
        // past the left or right edge is loaded whole from the plane (its
        // outside lanes read the row before or after, then masked off);
        // only at the plane's first and last bytes are lanes gathered.
        int x_out = sx < 0 || sx + MRT_PIXEL_VEC > width;
        mrt_vuchar x_in = MRT_AS_VUCHAR(MRT_CONVERT(char)((sx + MRT_LANES >= 0) & (sx + MRT_LANES < width)));
        #pragma unroll
        for (int j = 0; j < MRT_PIXEL_ROWS; ++j) {
          if ((uint)(sy0 + j) >= (uint)height) continue;
          __global const uchar* row = edges + (sy0 + j) * width;
          int start = (sy0 + j) * width + sx;
          mrt_vuchar e;
          if (!x_out) {
            e = mrt_vload(row + sx);
          } else if (start >= 0 && start + MRT_PIXEL_VEC <= plane) {
            e = mrt_vload(row + sx) & x_in;
          } else {
            uchar t[MRT_PIXEL_VEC];
            for (int i = 0; i < MRT_PIXEL_VEC; ++i) {
              int xi = sx + i;
              t[i] = (xi >= 0 && xi < width) ? row[mrt_clamp(xi, 0, width - 1)] : (uchar)0;
            }
            e = MRT_VLOAD(0, t);
          }
          count0[j] += e & (uchar)1;
          count1[j] += e & (uchar)2;
        }
      }
    }
    #pragma unroll
    for (int j = 0; j < MRT_PIXEL_ROWS; ++j) {
      total0[j] = mrt_add_sat_vuchar(total0[j], count0[j]);
      total1[j] = mrt_add_sat_vuchar(total1[j], count1[j] >> (uchar)1);
    }
  }
  mrt_vuchar lanes_in = MRT_AS_VUCHAR(MRT_CONVERT(char)(x0 + MRT_LANES < width));  // 0xff or 0
  mrt_vuchar in_frame = lanes_in & (uchar)1;
  int block = get_global_id(1) * mrt_block_cols(width) + get_global_id(0);
  int dirty = inside && mrt_block_dirty(score_flags, block);
  mrt_vuchar seen = (mrt_vuchar)(0);
  if (inside && (active || dirty)) {
    #pragma unroll
    for (int j = 0; j < MRT_PIXEL_ROWS; ++j) {
      int y = y0 + j;
      if (y >= height) break;
      mrt_vuchar row_seen = num_colors == 2 ? total0[j] | total1[j] : total0[j];
      seen |= row_seen;
      if (!dirty && !mrt_any_vuchar(row_seen)) continue;
      __global uchar* dst = scores + y * width + x0;
      if (x0 + MRT_PIXEL_VEC <= width) {
        mrt_store_vuchar(total0[j], dst, aligned);
        if (num_colors == 2) mrt_store_vuchar(total1[j], dst + plane, aligned);
      } else {
        uchar t0[MRT_PIXEL_VEC], t1[MRT_PIXEL_VEC];
        MRT_VSTORE(total0[j], 0, t0);
        MRT_VSTORE(total1[j], 0, t1);
        for (int i = 0; i < width - x0; ++i) {
          dst[i] = t0[i];
          if (num_colors == 2) dst[plane + i] = t1[i];
        }
      }
    }
  }
  if (inside && score_flags) score_flags[block] = (uchar)mrt_any_vuchar(seen & lanes_in);
  if (!counter) return;  // the same for the whole launch

  // Compaction fused in (compact_candidates' entries and semantics): the
  // scores are still in registers, and most blocks have none that pass.
  uint mine = 0;
  // (A threshold <= 0 passes every pixel, the 0 scores of skipped blocks too.)
  if (inside && (active || threshold <= 0)) {
    #pragma unroll
    for (int j = 0; j < MRT_PIXEL_ROWS; ++j) {
      if (y0 + j >= height) break;
      mrt_vuchar p0 = mrt_passes(total0[j], threshold) & in_frame;
      if (mrt_any_vuchar(p0)) mine += mrt_sum_lanes(p0);
      if (num_colors == 2) {
        mrt_vuchar p1 = mrt_passes(total1[j], threshold) & in_frame;
        if (mrt_any_vuchar(p1)) mine += mrt_sum_lanes(p1);
      }
    }
  }
  int lid = get_local_id(1) * MRT_PIXEL_LX + get_local_id(0);
  uint at = mrt_group_reserve(scan, &base, lid, MRT_PIXEL_LX * MRT_PIXEL_LY, mine, counter);
  // No return after the barriers: writes stop at the capacity instead.
  if (mine > 0 && at < capacity) {
    for (int j = 0; j < MRT_PIXEL_ROWS && y0 + j < height; ++j) {
      uchar t0[MRT_PIXEL_VEC], t1[MRT_PIXEL_VEC];
      MRT_VSTORE(total0[j], 0, t0);
      MRT_VSTORE(total1[j], 0, t1);
      for (int c = 0; c < num_colors; ++c)
        for (int i = 0; i < MRT_PIXEL_VEC && x0 + i < width; ++i) {
          uint v = c == 0 ? t0[i] : t1[i];
          if ((int)v < threshold) continue;
          if (at < capacity) list[at] = (uint2)((uint)(x0 + i) | ((uint)(y0 + j) << 16), v | ((uint)c << 8));
          ++at;
        }
    }
  }
}

// Pipeline step 6, circle scanning window: for every pixel, how many of the
// n sample points of the circle around it are edge pixels. The cost is the
// same whatever the number of robots in view.

// Both colour counts are kept in one word (colour 0 in bits 0-15, colour 1 in
// bits 16-31), so each sample point costs one load and one add.
MRT_INLINE uint mrt_spread_bits(uint e) { return (e & 1u) | ((e & 2u) << 15); }

// Launch: 2-D, local (MRT_PIXEL_LX, MRT_PIXEL_LY), global covering
// (width, height) rounded up to it. num_colors score planes are written.
__kernel __attribute__((reqd_work_group_size(MRT_PIXEL_LX, MRT_PIXEL_LY, 1)))
void csw_votes(__global const uchar* edges, int width, int height, __constant short2* offsets,
               int n_points, int num_colors, __global uchar* scores) {
  int x = get_global_id(0);
  int y = get_global_id(1);
  if (x >= width || y >= height) return;
  uint counts = 0;
  for (int k = 0; k < n_points; ++k) {
    int sx = x + offsets[k].x;
    int sy = y + offsets[k].y;
    // A clamped read masked to zero instead of a branch: no divergence
    // between the lanes of a group, and never a read outside the plane.
    int inside = sx >= 0 && sx < width && sy >= 0 && sy < height;
    uint e = edges[mrt_clamp(sy, 0, height - 1) * width + mrt_clamp(sx, 0, width - 1)];
    counts += inside ? mrt_spread_bits(e) : 0u;
  }
  int plane = width * height;
  scores[y * width + x] = (uchar)mrt_minu(counts & 0xffffu, 255u);
  if (num_colors == 2) scores[plane + y * width + x] = (uchar)mrt_minu(counts >> 16, 255u);
}

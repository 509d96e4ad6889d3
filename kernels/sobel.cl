// Pipeline step 5: 3x3 Sobel of each colour bit of the mask, thresholded to
// an edge bit. Large filled colour areas keep only their outlines.

MRT_INLINE int mrt_mask_at(__global const uchar* mask, int width, int height, int x, int y) {
  x = mrt_clamp(x, 0, width - 1);
  y = mrt_clamp(y, 0, height - 1);
  return mask[y * width + x];
}

// The gradient of the 1/8-normalised Sobel compared without dividing or
// taking a root, so that host references can match it bit for bit:
// (|Gx| + |Gy|) / 8 >= t <=> |Gx| + |Gy| >= 8 t, sqrt(Gx^2 + Gy^2) / 8 >= t
// <=> Gx^2 + Gy^2 >= 64 t^2.
MRT_INLINE int mrt_is_edge(int gx, int gy, int threshold, int exact) {
  if (exact) return gx * gx + gy * gy >= 64 * threshold * threshold;
  return mrt_abs(gx) + mrt_abs(gy) >= 8 * threshold;
}

// Edge bit of colour c from the 3x3 mask window. A set bit stands for a 255
// pixel, so the gradients are 255 times those of the bit plane.
MRT_INLINE int mrt_edge_bit(int ul, int u, int ur, int l, int r, int dl, int d, int dr, int c,
                            int threshold, int exact) {
  int b_ul = (ul >> c) & 1, b_u = (u >> c) & 1, b_ur = (ur >> c) & 1;
  int b_l = (l >> c) & 1, b_r = (r >> c) & 1;
  int b_dl = (dl >> c) & 1, b_d = (d >> c) & 1, b_dr = (dr >> c) & 1;
  int gx = 255 * ((b_ur + 2 * b_r + b_dr) - (b_ul + 2 * b_l + b_dl));
  int gy = 255 * ((b_dl + 2 * b_d + b_dr) - (b_ul + 2 * b_u + b_ur));
  return mrt_is_edge(gx, gy, threshold, exact);
}

// Launch: 2-D, local (MRT_PIXEL_LX, MRT_PIXEL_LY), global covering
// (width, height) rounded up to it. Both colour bits are always processed.
__kernel __attribute__((reqd_work_group_size(MRT_PIXEL_LX, MRT_PIXEL_LY, 1)))
void sobel_edges(__global const uchar* mask, int width, int height, int threshold, int exact,
                 __global uchar* edges) {
  int x = get_global_id(0);
  int y = get_global_id(1);
  // Whether the group's 3x3 windows all lie inside the frame. It is uniform
  // over the group, so the interior groups (nearly all) run plain, unclamped
  // loads, which CPUs vectorise as contiguous rows instead of gathers.
  int gx = get_group_id(0) * MRT_PIXEL_LX, gy = get_group_id(1) * MRT_PIXEL_LY;
  int inside = gx >= 1 && gy >= 1 && gx + MRT_PIXEL_LX < width && gy + MRT_PIXEL_LY < height;
  int ul, u, ur, l, r, dl, d, dr;
  if (inside) {
    __global const uchar* p = mask + y * width + x;
    ul = p[-width - 1]; u = p[-width]; ur = p[-width + 1];
    l = p[-1]; r = p[1];
    dl = p[width - 1]; d = p[width]; dr = p[width + 1];
  } else {
    ul = mrt_mask_at(mask, width, height, x - 1, y - 1);
    u = mrt_mask_at(mask, width, height, x, y - 1);
    ur = mrt_mask_at(mask, width, height, x + 1, y - 1);
    l = mrt_mask_at(mask, width, height, x - 1, y);
    r = mrt_mask_at(mask, width, height, x + 1, y);
    dl = mrt_mask_at(mask, width, height, x - 1, y + 1);
    d = mrt_mask_at(mask, width, height, x, y + 1);
    dr = mrt_mask_at(mask, width, height, x + 1, y + 1);
  }
  // Two calls, not a loop over c: PoCL 3.1 leaves a work-group scalar when
  // the per-item body keeps a small loop.
  uchar out = (uchar)(mrt_edge_bit(ul, u, ur, l, r, dl, d, dr, 0, threshold, exact) |
                      (mrt_edge_bit(ul, u, ur, l, r, dl, d, dr, 1, threshold, exact) << 1));
  if (x < width && y < height) edges[y * width + x] = out;
}

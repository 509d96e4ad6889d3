// Pipeline step 5: 3x3 Sobel of each colour bit of the mask, thresholded to
// an edge bit. Large filled colour areas keep only their outlines.

MRT_INLINE int mrt_mask_at(__global const uchar* mask, int width, int height, int x, int y) {
  x = clamp(x, 0, width - 1);
  y = clamp(y, 0, height - 1);
  return mask[y * width + x];
}

// The gradient of the 1/8-normalised Sobel compared without dividing or
// taking a root, so that host references can match it bit for bit:
// (|Gx| + |Gy|) / 8 >= t <=> |Gx| + |Gy| >= 8 t, sqrt(Gx^2 + Gy^2) / 8 >= t
// <=> Gx^2 + Gy^2 >= 64 t^2.
MRT_INLINE int mrt_is_edge(int gx, int gy, int threshold, int exact) {
  if (exact) return gx * gx + gy * gy >= 64 * threshold * threshold;
  return (int)(abs(gx) + abs(gy)) >= 8 * threshold;
}

__kernel __attribute__((reqd_work_group_size(MRT_PIXEL_LX, MRT_PIXEL_LY, 1)))
void sobel_edges(__global const uchar* mask, int width, int height, int threshold, int exact,
                 __global uchar* edges) {
  int x = get_global_id(0);
  int y = get_global_id(1);
  if (x >= width || y >= height) return;
  int ul = mrt_mask_at(mask, width, height, x - 1, y - 1);
  int u = mrt_mask_at(mask, width, height, x, y - 1);
  int ur = mrt_mask_at(mask, width, height, x + 1, y - 1);
  int l = mrt_mask_at(mask, width, height, x - 1, y);
  int r = mrt_mask_at(mask, width, height, x + 1, y);
  int dl = mrt_mask_at(mask, width, height, x - 1, y + 1);
  int d = mrt_mask_at(mask, width, height, x, y + 1);
  int dr = mrt_mask_at(mask, width, height, x + 1, y + 1);

  uchar out = 0;
  for (int c = 0; c < 2; ++c) {
    // A set bit is a 255 pixel: the Sobel of a 0/255 image is 255 times the
    // Sobel of the bit plane.
    int b_ul = (ul >> c) & 1, b_u = (u >> c) & 1, b_ur = (ur >> c) & 1;
    int b_l = (l >> c) & 1, b_r = (r >> c) & 1;
    int b_dl = (dl >> c) & 1, b_d = (d >> c) & 1, b_dr = (dr >> c) & 1;
    int gx = 255 * ((b_ur + 2 * b_r + b_dr) - (b_ul + 2 * b_l + b_dl));
    int gy = 255 * ((b_dl + 2 * b_d + b_dr) - (b_ul + 2 * b_u + b_ur));
    out |= (uchar)(mrt_is_edge(gx, gy, threshold, exact) << c);
  }
  edges[y * width + x] = out;
}

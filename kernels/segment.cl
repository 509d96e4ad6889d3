// Pipeline steps 1-4 in one pass: bilinear debayer, RGB -> HSV, colour mask
// and the optional 2x downscale. Fusing them means the full-resolution RGB
// image never exists, and with step 2 only the kept pixels are computed.

// mirror != 0 mirrors out-of-frame indices; 0 is for sites known to have
// all neighbours inside, where plain indices let CPUs use vector loads.
MRT_INLINE int mrt_mosaic_at(__global const uchar* mosaic, int stride, int width, int height,
                             int mirror, int x, int y) {
  if (mirror) return mosaic[mrt_reflect101(y, height) * stride + mrt_reflect101(x, width)];
  return mosaic[y * stride + x];
}

// Bilinear debayer of one site (REFERENCE.md step 1), rounded to integers.
// Out-of-frame neighbours are mirrored reflect-101 so they keep their colour.
MRT_INLINE int3 mrt_debayer_at(__global const uchar* mosaic, int stride, int width, int height,
                               int bayer, int mirror, int x, int y) {
  int c = mrt_mosaic_at(mosaic, stride, width, height, mirror, x, y);
  int l = mrt_mosaic_at(mosaic, stride, width, height, mirror, x - 1, y);
  int r = mrt_mosaic_at(mosaic, stride, width, height, mirror, x + 1, y);
  int u = mrt_mosaic_at(mosaic, stride, width, height, mirror, x, y - 1);
  int d = mrt_mosaic_at(mosaic, stride, width, height, mirror, x, y + 1);
  int ul = mrt_mosaic_at(mosaic, stride, width, height, mirror, x - 1, y - 1);
  int ur = mrt_mosaic_at(mosaic, stride, width, height, mirror, x + 1, y - 1);
  int dl = mrt_mosaic_at(mosaic, stride, width, height, mirror, x - 1, y + 1);
  int dr = mrt_mosaic_at(mosaic, stride, width, height, mirror, x + 1, y + 1);

  int cross = (l + r + u + d + 2) >> 2;
  int diag = (ul + ur + dl + dr + 2) >> 2;
  int row = (l + r + 1) >> 1;
  int col = (u + d + 1) >> 1;

  int site = mrt_bayer_site(bayer, x, y);
  int red_row = (y & 1) == mrt_bayer_red_site(bayer).y;
  int r_val = site == MRT_SITE_RED ? c : (site == MRT_SITE_BLUE ? diag : (red_row ? row : col));
  int g_val = site == MRT_SITE_GREEN ? c : cross;
  int b_val = site == MRT_SITE_BLUE ? c : (site == MRT_SITE_RED ? diag : (red_row ? col : row));
  return (int3)(r_val, g_val, b_val);
}

// Launch: 2-D, local (MRT_PIXEL_LX, MRT_PIXEL_LY), global covering
// (out_width, out_height) rounded up to it; out_width = width / step.
__kernel __attribute__((reqd_work_group_size(MRT_PIXEL_LX, MRT_PIXEL_LY, 1)))
void segment_colors(__global const uchar* mosaic, int stride, int width, int height, int bayer,
                    int step, int out_width, int out_height, uint range0_lo, uint range0_hi,
                    uint range1_lo, uint range1_hi, int num_colors, __global uchar* mask) {
  int ox = get_global_id(0);
  int oy = get_global_id(1);
  if (ox >= out_width || oy >= out_height) return;
  // Decided per work-group, so that the branch is uniform and the interior
  // groups (nearly all) run without any mirroring.
  int gx = get_group_id(0) * MRT_PIXEL_LX, gy = get_group_id(1) * MRT_PIXEL_LY;
  int mirror = gx * step < 1 || (gx + MRT_PIXEL_LX - 1) * step + 1 >= width || gy * step < 1 ||
               (gy + MRT_PIXEL_LY - 1) * step + 1 >= height;
  int3 rgb = mirror ? mrt_debayer_at(mosaic, stride, width, height, bayer, 1, ox * step, oy * step)
                    : mrt_debayer_at(mosaic, stride, width, height, bayer, 0, ox * step, oy * step);
  uchar bits = (uchar)mrt_rgb_in_range(rgb.x, rgb.y, rgb.z, range0_lo, range0_hi);
  if (num_colors == 2)
    bits |= (uchar)(mrt_rgb_in_range(rgb.x, rgb.y, rgb.z, range1_lo, range1_hi) << 1);
  mask[oy * out_width + ox] = bits;
}

// Debug and test view of the same debayer: RGB (w = 0) per full-res pixel.
__kernel __attribute__((reqd_work_group_size(MRT_PIXEL_LX, MRT_PIXEL_LY, 1)))
void debayer_rgb(__global const uchar* mosaic, int stride, int width, int height, int bayer,
                 __global uchar4* rgb) {
  int x = get_global_id(0);
  int y = get_global_id(1);
  if (x >= width || y >= height) return;
  int3 c = mrt_debayer_at(mosaic, stride, width, height, bayer, 1, x, y);
  rgb[y * width + x] = (uchar4)((uchar)c.x, (uchar)c.y, (uchar)c.z, (uchar)0);
}

// Pipeline step 6, circular Hough transform: every edge pixel votes for the
// centres it could belong to. Each work-group owns one tile of accumulator
// cells in local memory and counts only the votes that land in it, so votes
// never collide across groups and no global atomics are needed; the price is
// that edge pixels within max_offset of a tile are read by its neighbours too.
// With the same offset table the result equals csw_votes exactly.

// Launch: 1-D, local MRT_CHT_LOCAL, global = tiles * MRT_CHT_LOCAL with
// tiles = ceil(width / MRT_CHT_TILE_X) * ceil(height / MRT_CHT_TILE_Y);
// max_offset = the largest |dx| or |dy| of the table (detect::max_offset).

#define MRT_CHT_CELLS (MRT_CHT_TILE_X * MRT_CHT_TILE_Y)

__kernel __attribute__((reqd_work_group_size(MRT_CHT_LOCAL, 1, 1)))
void cht_votes(__global const uchar* edges, int width, int height, __constant short2* offsets,
               int n_points, int max_offset, int num_colors, __global uchar* scores) {
  // Colour 0 counts in bits 0-15, colour 1 in bits 16-31: an edge pixel of
  // both colours votes with one atomic.
  __local uint acc[MRT_CHT_CELLS];

  int lid = get_local_id(0);
  int tiles_x = (width + MRT_CHT_TILE_X - 1) / MRT_CHT_TILE_X;
  int tiles_y = (height + MRT_CHT_TILE_Y - 1) / MRT_CHT_TILE_Y;
  int group = get_group_id(0);
  // Surplus groups leave as a whole, before any barrier.
  if (group >= tiles_x * tiles_y) return;
  int tx0 = (group % tiles_x) * MRT_CHT_TILE_X;
  int ty0 = (group / tiles_x) * MRT_CHT_TILE_Y;

  for (int i = lid; i < MRT_CHT_CELLS; i += MRT_CHT_LOCAL) acc[i] = 0;
  barrier(CLK_LOCAL_MEM_FENCE);

  // The edge pixels that can vote into this tile, clipped to the frame.
  int x0 = mrt_max(tx0 - max_offset, 0);
  int y0 = mrt_max(ty0 - max_offset, 0);
  int x1 = mrt_min(tx0 + MRT_CHT_TILE_X + max_offset, width);
  int y1 = mrt_min(ty0 + MRT_CHT_TILE_Y + max_offset, height);
  int rw = x1 - x0;
  int n = rw * (y1 - y0);
  uint colour_mask = (num_colors == 2) ? 3u : 1u;
  // Walk the region row-major, stepping (x, y) instead of dividing per pixel.
  int step_x = MRT_CHT_LOCAL % rw;
  int step_y = MRT_CHT_LOCAL / rw;
  int rx = lid % rw;
  int ry = lid / rw;
  for (int i = lid; i < n; i += MRT_CHT_LOCAL) {
    uint e = edges[(y0 + ry) * width + x0 + rx] & colour_mask;
    if (e) {
      uint vote = (e & 1u) | ((e & 2u) << 15);
      int cx0 = x0 + rx - tx0;
      int cy0 = y0 + ry - ty0;
      for (int k = 0; k < n_points; ++k) {
        int cx = cx0 - offsets[k].x;
        int cy = cy0 - offsets[k].y;
        if (cx >= 0 && cx < MRT_CHT_TILE_X && cy >= 0 && cy < MRT_CHT_TILE_Y)
          atomic_add(&acc[cy * MRT_CHT_TILE_X + cx], vote);
      }
    }
    rx += step_x;
    ry += step_y;
    if (rx >= rw) {
      rx -= rw;
      ry += 1;
    }
  }
  barrier(CLK_LOCAL_MEM_FENCE);

  int plane = width * height;
  for (int i = lid; i < MRT_CHT_CELLS; i += MRT_CHT_LOCAL) {
    int x = tx0 + i % MRT_CHT_TILE_X;
    int y = ty0 + i / MRT_CHT_TILE_X;
    if (x < width && y < height) {
      uint a = acc[i];
      scores[y * width + x] = (uchar)mrt_minu(a & 0xffffu, 255u);
      if (num_colors == 2) scores[plane + y * width + x] = (uchar)mrt_minu(a >> 16, 255u);
    }
  }
}

// Per-region white balance: the region grid, grey-world gains on tinted
// frames and the balancing of raw crops.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "decode/white_balance.hpp"

using namespace mrt::decode;

namespace {

// A GRBG frame of a grey floor (level about `level`, with noise and a few
// saturated red blobs) seen through per-quadrant channel gains.
std::vector<uint8_t> tinted_floor(int w, int h, const double gains[4][3], double level, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 4.0);
  std::vector<uint8_t> f(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int q = (y >= h / 2 ? 2 : 0) + (x >= w / 2 ? 1 : 0);
      // GRBG: row 0 G R, row 1 B G.
      const int channel = (y & 1) == 0 ? ((x & 1) ? 0 : 1) : ((x & 1) ? 1 : 2);
      const bool blob = std::hypot((x % 200) - 100, (y % 200) - 100) < 12;  // ring-coloured clutter
      const double base = blob ? (channel == 0 ? 220 : 40) : level;
      const double v = base * gains[q][channel] + noise(rng);
      f[static_cast<size_t>(y) * w + x] = static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
  return f;
}

}  // namespace

TEST_CASE("region grid: camera tiles, 64 px sides, every pixel in one region", "[white-balance]") {
  const RegionGrid g = make_region_grid(2048, 2048, 2, 2);
  CHECK(g.cols == 2);
  CHECK(g.rows == 2);
  CHECK(g.region_width == 1024);
  CHECK(g.region_height == 1024);
  CHECK(g.region_of(1023, 1023) == 0);
  CHECK(g.region_of(1024, 0) == 1);
  CHECK(g.region_of(0, 1024) == 2);
  CHECK(g.region_of(2047, 2047) == 3);
  CHECK(g.region_of(-5, 5000) == 2);  // outside: the nearest region
  // Sides rounded up to 64 px; a grid finer than that loses its empty regions.
  const RegionGrid odd = make_region_grid(1000, 130, 3, 5);
  CHECK(odd.region_width % kRegionAlignPx == 0);
  CHECK(odd.region_height % kRegionAlignPx == 0);
  CHECK(odd.cols * odd.region_width >= 1000);
  CHECK((odd.cols - 1) * odd.region_width < 1000);
  CHECK(odd.rows == 3);  // 64 + 64 + the last 2 rows
  int area = 0;
  for (int i = 0; i < odd.count(); ++i) area += odd.bounds(i).area();
  CHECK(area == 1000 * 130);
}

TEST_CASE("grey-world gains undo each camera's tint, and a balanced camera gets exactly 1", "[white-balance]") {
  const int w = 1024, h = 1024;
  const double tint[4][3] = {{1.3, 1.0, 0.7}, {1.0, 1.0, 1.0}, {0.75, 1.0, 1.25}, {1.01, 1.0, 0.98}};
  const std::vector<uint8_t> frame = tinted_floor(w, h, tint, 90, 3);
  const MosaicSource src(frame.data(), w, h, w);
  const std::vector<ChannelGains> g = grey_world_gains(src, MRT_BAYER_GRBG, make_region_grid(w, h, 2, 2));
  REQUIRE(g.size() == 4);
  for (int q = 0; q < 4; ++q) {
    INFO("camera " << q << ": gains " << g[size_t(q)].r << " " << g[size_t(q)].g << " " << g[size_t(q)].b);
    CHECK(g[size_t(q)].g == kGainOne);
    const bool balanced = std::abs(tint[q][0] - 1) < 0.04 && std::abs(tint[q][2] - 1) < 0.04;
    if (balanced) {
      CHECK(g[size_t(q)].identity());
    } else {
      CHECK(g[size_t(q)].r == Approx(kGainOne / tint[q][0]).epsilon(0.03));
      CHECK(g[size_t(q)].b == Approx(kGainOne / tint[q][2]).epsilon(0.03));
    }
  }
}

TEST_CASE("balancing a crop scales each site by its own region's gain of its colour", "[white-balance]") {
  WhiteBalance wb;
  wb.grid = make_region_grid(256, 128, 2, 1);  // regions x < 128 and x >= 128
  wb.gains = {ChannelGains{kGainOne * 2, kGainOne, kGainOne / 2}, ChannelGains{}};
  Image crop(6, 8, kGray8);
  crop.setTo(100);
  crop.at<uint8_t>(0, 1) = 200;  // a red site (GRBG row 0, odd column) that clips at 255
  apply_white_balance(crop, 124, -2, MRT_BAYER_GRBG, wb);  // columns 124..131, rows -2..3 (mirrored rows)
  for (int r = 0; r < crop.rows; ++r)
    for (int c = 0; c < crop.cols; ++c) {
      const int x = 124 + c, y = -2 + r;
      const int colour = (y & 1) == 0 ? ((x & 1) ? 0 : 1) : ((x & 1) ? 1 : 2);
      int want = 100;
      if (x < 128) want = colour == 0 ? 200 : (colour == 2 ? 50 : 100);
      if (r == 0 && c == 1) want = 255;
      INFO("x " << x << " y " << y);
      CHECK(int(crop.at<uint8_t>(r, c)) == want);
    }
  // Gains 1 leave a crop as it is.
  WhiteBalance ones;
  ones.grid = wb.grid;
  ones.gains.resize(2);
  Image same(4, 4, kGray8);
  same.setTo(77);
  apply_white_balance(same, 0, 0, MRT_BAYER_GRBG, ones);
  for (int r = 0; r < same.rows; ++r)
    for (int c = 0; c < same.cols; ++c) CHECK(int(same.at<uint8_t>(r, c)) == 77);
}

TEST_CASE("grey-world gains of a frame held as four tiles are the whole frame's, tiles of odd width too",
          "[white-balance]") {
  // 1030 x 1030: tiles of 515 x 515, so the cells at the tiles' vertical
  // edge straddle two buffers; rows padded to 520 bytes.
  const int w = 1030, h = 1030, half = w / 2;
  const size_t tile_stride = 520;
  const double tint[4][3] = {{1.3, 1.0, 0.7}, {1.0, 1.0, 1.0}, {0.75, 1.0, 1.25}, {1.2, 1.0, 1.15}};
  const std::vector<uint8_t> frame = tinted_floor(w, h, tint, 90, 7);
  std::vector<uint8_t> tiles[4];
  const uint8_t* tile_ptrs[4];
  for (int t = 0; t < 4; ++t) {
    tiles[t].assign(tile_stride * half, 0);
    const int x0 = (t & 1) * half, y0 = (t >> 1) * half;
    for (int y = 0; y < half; ++y)
      std::copy_n(&frame[static_cast<size_t>(y0 + y) * w + x0], half, &tiles[t][static_cast<size_t>(y) * tile_stride]);
    tile_ptrs[t] = tiles[t].data();
  }
  const MosaicSource whole(frame.data(), w, h, w), tiled(tile_ptrs, w, h, tile_stride);
  for (const mrt_bayer bayer : {MRT_BAYER_GRBG, MRT_BAYER_RGGB, MRT_BAYER_BGGR, MRT_BAYER_GBRG})
    for (const int cells : {1, 2, 3}) {
      INFO("pattern " << bayer << ", grid " << cells << " x " << cells);
      const RegionGrid grid = make_region_grid(w, h, cells, cells);
      const std::vector<ChannelGains> a = grey_world_gains(whole, bayer, grid), b = grey_world_gains(tiled, bayer, grid);
      REQUIRE(a.size() == b.size());
      int corrected = 0;
      for (size_t i = 0; i < a.size(); ++i) {
        CHECK(a[i].r == b[i].r);
        CHECK(a[i].g == b[i].g);
        CHECK(a[i].b == b[i].b);
        corrected += !a[i].identity();
      }
      // Read in its own pattern, the tints are measured (not every region
      // left at 1); in another, the channels mix and may average out.
      if (bayer == MRT_BAYER_GRBG) CHECK(corrected > 0);
    }
}

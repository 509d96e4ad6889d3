#include <catch2/catch.hpp>

#include <vector>

#include "decode/mosaic_source.hpp"
#include "decode/opencv_reference.hpp"

using mrt::decode::bayer_at;
using mrt::decode::MosaicSource;
using mrt::decode::cv_view;
using mrt::decode::Image;

namespace {

// A frame whose every pixel tells its own position.
std::vector<uint8_t> numbered(int w, int h) {
  std::vector<uint8_t> f(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) f[static_cast<size_t>(y) * w + x] = static_cast<uint8_t>((x * 7 + y * 13) & 0xff);
  return f;
}

int reflect(int v, int n) {
  while (v < 0 || v >= n) v = v < 0 ? -v : 2 * (n - 1) - v;
  return v;
}

}  // namespace

TEST_CASE("mosaic source: one buffer and four tiles give the same crops", "[decode][mosaic]") {
  const int W = 64, H = 48;
  const std::vector<uint8_t> frame = numbered(W, H);
  // Tiles with padding beyond their width, as camera buffers often have.
  const int tw = W / 2, th = H / 2, ts = tw + 5;
  std::vector<uint8_t> tiles[4];
  for (int t = 0; t < 4; ++t) {
    tiles[t].assign(static_cast<size_t>(ts) * th, 0xee);
    for (int y = 0; y < th; ++y)
      for (int x = 0; x < tw; ++x)
        tiles[t][static_cast<size_t>(y) * ts + x] = frame[static_cast<size_t>(y + (t / 2) * th) * W + x + (t % 2) * tw];
  }
  const uint8_t* ptrs[4] = {tiles[0].data(), tiles[1].data(), tiles[2].data(), tiles[3].data()};
  const MosaicSource one(frame.data(), W, H, W);
  const MosaicSource four(ptrs, W, H, ts);
  REQUIRE(one.width() == W);
  REQUIRE(four.height() == H);
  for (int y0 : {-10, -1, 0, 13, 20, 40, 60})
    for (int x0 : {-12, -3, 0, 17, 30, 50, 70}) {
      Image a, b;
      one.copy_crop(x0, y0, 20, 14, a);
      four.copy_crop(x0, y0, 20, 14, b);
      REQUIRE(a.rows == 14);
      REQUIRE(a.cols == 20);
      for (int r = 0; r < 14; ++r)
        for (int c = 0; c < 20; ++c) {
          const uint8_t want = frame[static_cast<size_t>(reflect(y0 + r, H)) * W + reflect(x0 + c, W)];
          REQUIRE(a.at<uint8_t>(r, c) == want);
          REQUIRE(b.at<uint8_t>(r, c) == want);
        }
    }
}

TEST_CASE("mosaic source: reflect-101 keeps the Bayer parity", "[decode][mosaic]") {
  const std::vector<uint8_t> frame = numbered(16, 16);
  const MosaicSource src(frame.data(), 16, 16, 16);
  Image crop;
  src.copy_crop(-6, -6, 40, 40, crop);
  for (int r = 0; r < 40; ++r)
    for (int c = 0; c < 40; ++c) {
      const int x = reflect(c - 6, 16), y = reflect(r - 6, 16);
      CHECK(((x ^ (c - 6)) & 1) == 0);
      CHECK(((y ^ (r - 6)) & 1) == 0);
      CHECK(crop.at<uint8_t>(r, c) == frame[y * 16 + x]);
    }
}

TEST_CASE("mosaic source: bad input never crashes", "[decode][mosaic]") {
  Image crop;
  const MosaicSource none;
  CHECK(none.empty());
  none.copy_crop(0, 0, 4, 4, crop);
  CHECK(crop.rows == 4);
  CHECK(cv::countNonZero(cv_view(crop)) == 0);
  const MosaicSource bad(static_cast<const uint8_t*>(nullptr), 10, 10, 10);
  CHECK(bad.empty());
  const uint8_t* null_tiles[4] = {nullptr, nullptr, nullptr, nullptr};
  CHECK(MosaicSource(null_tiles, 8, 8, 4).empty());
  const std::vector<uint8_t> px(4, 9);
  const MosaicSource tiny(px.data(), 1, 1, 1);
  tiny.copy_crop(-100, -100, 5, 5, crop);
  CHECK(cv::countNonZero(cv_view(crop) == 9) == 25);
  tiny.copy_crop(0, 0, -3, 2, crop);
  CHECK(crop.empty());
}

TEST_CASE("mosaic source: Bayer pattern of shifted crops", "[decode][mosaic]") {
  CHECK(bayer_at(MRT_BAYER_GRBG, 0, 0) == MRT_BAYER_GRBG);
  CHECK(bayer_at(MRT_BAYER_GRBG, 1, 0) == MRT_BAYER_RGGB);
  CHECK(bayer_at(MRT_BAYER_GRBG, 0, 1) == MRT_BAYER_BGGR);
  CHECK(bayer_at(MRT_BAYER_GRBG, 1, 1) == MRT_BAYER_GBRG);
  CHECK(bayer_at(MRT_BAYER_RGGB, -1, 2) == MRT_BAYER_GRBG);
  CHECK(bayer_at(MRT_BAYER_BGGR, 4, -3) == MRT_BAYER_GRBG);
}

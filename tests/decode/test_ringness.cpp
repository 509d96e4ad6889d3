// ringness_from_mosaic against the OpenCV path it replaces (cvtColor
// bilinear demosaic + ringness_image): equal on every pixel but the outer one,
// and each pixel's neighbourhood the ringness of its neighbours.
#include <catch2/catch.hpp>

#include <random>

#include <opencv2/imgproc.hpp>

#include "decode/mosaic_source.hpp"
#include "decode/opencv_reference.hpp"
#include "decode/ringness_image.hpp"

using namespace mrt::decode;

namespace {

// Neighbourhood pixels that disagree with the ringness they hold: byte k
// of (x, y) is the ringness of (x + (k & 1), y + (k >> 1)), 0 beyond the crop.
int bad_neighbourhoods(const Image& quads, const Rect& where) {
  int bad = 0;
  for (int y = where.y; y < where.y + where.height; ++y)
    for (int x = where.x; x < where.x + where.width; ++x) {
      const uint32_t q = ringness_quad(quads, x, y);
      for (int k = 0; k < 4; ++k) {
        const int nx = x + (k & 1), ny = y + (k >> 1);
        const int want = nx < quads.cols && ny < quads.rows ? ringness_at(quads, nx, ny) : 0;
        bad += static_cast<int>((q >> (8 * k)) & 0xFF) != want;
      }
    }
  return bad;
}

}  // namespace

TEST_CASE("ringness from the mosaic equals the demosaiced ringness", "[decode][ringness]") {
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> byte(0, 255);
  const cv::Size sizes[] = {{58, 58}, {20, 20}, {17, 23}, {33, 18}, {3, 3}, {66, 40}};
  for (const cv::Size& size : sizes) {
    for (int pattern = 0; pattern < 4; ++pattern) {
      for (int color = 0; color < 2; ++color) {
        cv::Mat raw(size, CV_8UC1);
        // Mixed content: noise, and smooth areas with colour structure.
        for (int y = 0; y < size.height; ++y)
          for (int x = 0; x < size.width; ++x)
            raw.at<uint8_t>(y, x) = static_cast<uint8_t>(
                (y + x) % 7 == 0 ? byte(rng) : ((x & 1) ? 200 : 40) + ((y & 1) ? -30 : 20) + byte(rng) % 9);
        cv::Mat bgr, want;
        cv::cvtColor(raw, bgr, opencv_bayer_to_bgr(static_cast<mrt_bayer>(pattern)));
        opencv_ringness_image(bgr, color, want);
        Image got;
        ringness_from_mosaic(image_from(raw), static_cast<mrt_bayer>(pattern), color, got);
        REQUIRE(got.rows == raw.rows);
        REQUIRE(got.cols == raw.cols);
        REQUIRE(got.type() == kQuad8);
        int bad = 0, outer = 0;
        for (int y = 0; y < size.height; ++y)
          for (int x = 0; x < size.width; ++x) {
            const bool on_edge = x == 0 || y == 0 || x == size.width - 1 || y == size.height - 1;
            if (on_edge)
              outer += ringness_at(got, x, y) != 0;
            else
              bad += ringness_at(got, x, y) != want.at<float>(y, x);
          }
        INFO("size " << size.width << "x" << size.height << " pattern " << pattern << " colour " << color);
        CHECK(bad == 0);
        CHECK(outer == 0);
        CHECK(bad_neighbourhoods(got, Rect(0, 0, size.width, size.height)) == 0);
      }
    }
  }
}

TEST_CASE("ringness from the mosaic inside a rectangle equals the whole crop's there", "[decode][ringness]") {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  Image raw(66, 66, kGray8);
  for (int y = 0; y < raw.rows; ++y)
    for (int x = 0; x < raw.cols; ++x) raw.at<uint8_t>(y, x) = static_cast<uint8_t>(byte(rng));
  // Inside, at the crop's edges, wider than the crop, a column, empty.
  const Rect rois[] = {{11, 9, 44, 44}, {0, 0, 20, 17}, {50, 40, 16, 26},
                           {-5, 3, 80, 7},  {33, 0, 1, 66}, {5, 5, 0, 0}};
  for (int pattern = 0; pattern < 4; ++pattern) {
    for (const Rect& roi : rois) {
      Image whole, part(raw.size(), kQuad8);
      part.setTo(7);
      ringness_from_mosaic(raw, static_cast<mrt_bayer>(pattern), 0, whole);
      ringness_from_mosaic(raw, static_cast<mrt_bayer>(pattern), 0, part, &roi);
      const Rect in = roi & Rect(0, 0, raw.cols, raw.rows);
      const uint32_t untouched = 0x07070707u;  // the setTo(7) it was filled with
      int bad = 0, outside_rows = 0;
      for (int y = 0; y < raw.rows; ++y)
        for (int x = 0; x < raw.cols; ++x) {
          const uint32_t got = ringness_quad(part, x, y);
          if (in.contains(x, y) && got != ringness_quad(whole, x, y)) ++bad;
          // Rows outside the rectangle are left as they were.
          if ((y < in.y || y >= in.y + in.height) && got != untouched) ++outside_rows;
        }
      INFO("pattern " << pattern << " roi " << roi.x << "," << roi.y << " " << roi.width << "x" << roi.height);
      CHECK(bad == 0);
      CHECK(outside_rows == 0);
    }
  }
}

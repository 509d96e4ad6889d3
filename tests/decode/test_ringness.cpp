// ringness_from_mosaic against the OpenCV path it replaces (cvtColor
// bilinear demosaic + ringness_image): equal on every pixel but the outer one.
#include <catch2/catch.hpp>

#include <random>

#include <opencv2/imgproc.hpp>

#include "decode/mosaic_source.hpp"
#include "decode/ringness_image.hpp"

using namespace mrt::decode;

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
        cv::Mat bgr, want, got;
        cv::cvtColor(raw, bgr, opencv_bayer_to_bgr(static_cast<mrt_bayer>(pattern)));
        ringness_image(bgr, color, want);
        ringness_from_mosaic(raw, static_cast<mrt_bayer>(pattern), color, got);
        REQUIRE(got.size() == raw.size());
        REQUIRE(got.type() == CV_32F);
        int bad = 0;
        for (int y = 1; y < size.height - 1; ++y)
          for (int x = 1; x < size.width - 1; ++x)
            if (got.at<float>(y, x) != want.at<float>(y, x)) ++bad;
        INFO("size " << size.width << "x" << size.height << " pattern " << pattern << " colour " << color);
        CHECK(bad == 0);
      }
    }
  }
}

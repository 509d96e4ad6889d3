// decode/image.hpp: the decoder's own image, rectangle and point, which
// stand in for OpenCV's in libmrt, against OpenCV's meaning of them.
#include <catch2/catch.hpp>

#include <opencv2/core.hpp>

#include "decode/image.hpp"
#include "decode/opencv_reference.hpp"

using namespace mrt::decode;

TEST_CASE("Rect intersection and containment as cv::Rect's", "[decode][image]") {
  const Rect boxes[] = {{0, 0, 10, 10}, {5, 5, 10, 10}, {-3, 2, 4, 20}, {20, 20, 1, 1}, {3, 3, 0, 5}, {9, 0, 1, 10}};
  for (const Rect& a : boxes)
    for (const Rect& b : boxes) {
      const Rect got = a & b;
      const cv::Rect want = cv::Rect(a.x, a.y, a.width, a.height) & cv::Rect(b.x, b.y, b.width, b.height);
      CHECK(got.empty() == want.empty());
      if (!want.empty()) CHECK(got == Rect(want.x, want.y, want.width, want.height));
      CHECK(got.area() == (want.empty() ? 0 : want.area()));
      for (int y = -4; y < 22; ++y)
        for (int x = -4; x < 22; ++x) REQUIRE(a.contains(x, y) == cv::Rect(a.x, a.y, a.width, a.height).contains({x, y}));
    }
}

TEST_CASE("Image: create keeps a buffer of the same shape, views in OpenCV see the same pixels", "[decode][image]") {
  Image img(3, 5, kQuad8);
  CHECK(img.step == 20);
  CHECK(img.elemSize() == 4);
  img.setTo(0);
  img.at<uint32_t>(2, 4) = 0x01020304u;
  const uint8_t* before = img.data;
  img.create(3, 5, kQuad8);
  CHECK(img.data == before);  // the same shape: pixels kept, as cv::Mat::create does
  CHECK(img.at<uint32_t>(2, 4) == 0x01020304u);
  const cv::Mat view = cv_view(img);
  CHECK(view.type() == CV_8UC4);
  CHECK(view.at<cv::Vec4b>(2, 4)[0] == 4);
  Image copy;
  img.copyTo(copy);
  CHECK(copy.data != img.data);
  CHECK(copy.at<uint32_t>(2, 4) == 0x01020304u);
  Image gray = image_from(cv::Mat(2, 3, CV_8UC1, cv::Scalar(9)));
  CHECK(gray.type() == kGray8);
  CHECK(gray.at<uint8_t>(1, 2) == 9);
  gray.create(-1, 4, kGray8);
  CHECK(gray.empty());
  const Point2d d = Point2d(3, 4) - Point2d(1, 1);
  CHECK(d.x == 2);
  CHECK((d * 2.0).y == 6);
}

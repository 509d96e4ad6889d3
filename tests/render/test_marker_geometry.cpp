// Conventions of MARKER.md checked on rendered pixels: heading, y down,
// "+y to the robot's right", barcode bit order, part colours.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "frame_probe.hpp"
#include "marker_renderer.hpp"

using namespace mrt::render;
using mrt_test::clean_scene;

namespace {

// Image point of marker point (u, v), written out from MARKER.md instead of
// using the library's transform: forward f = (cos h, sin h) and the robot's
// right r = (-sin h, cos h) (f turned a quarter clockwise on a y-down image).
void image_point(const RobotSpec& rb, double R, double u, double v, int& x, int& y) {
  double fx = std::cos(rb.heading), fy = std::sin(rb.heading);
  x = static_cast<int>(std::lround(rb.x + R * (u * fx - v * fy)));
  y = static_cast<int>(std::lround(rb.y + R * (u * fy + v * fx)));
}

// Pixel value expected for an sRGB colour at (x, y) with no lighting/noise.
int expect(const Rgb& c, mrt_bayer bayer, int x, int y) {
  int ch = bayer_channel(bayer, x, y);
  return static_cast<int>(std::lround(ch == 0 ? c.r : ch == 1 ? c.g : c.b));
}

}  // namespace

TEST_CASE("marker model: parts at known points", "[render][geometry]") {
  CHECK(marker_part_at(0.92, 0, 0) == MarkerPart::Ring);
  CHECK(marker_part_at(0, -0.99, 0) == MarkerPart::Ring);
  CHECK(marker_part_at(1.01, 0, 0) == MarkerPart::Outside);
  CHECK(marker_part_at(0.5, 0, 0) == MarkerPart::Pentagon);
  CHECK(marker_part_at(0.70, 0.1, 0) == MarkerPart::Disc);   // beside the tip
  CHECK(marker_part_at(0.1, 0.5, 0) == MarkerPart::Disc);    // beyond the flat side
  CHECK(marker_part_at(-0.08, 0, 0) == MarkerPart::Disc);    // gap before the barcode
  for (int b = 0; b < 6; ++b) {
    double u, v;
    barcode_cell_centre(b, u, v);
    CHECK(barcode_bit_at(u, v) == b);
    CHECK(marker_part_at(u, v, 1 << b) == MarkerPart::CellBlack);
    CHECK(marker_part_at(u, v, 63 ^ (1 << b)) == MarkerPart::CellWhite);
  }
  double u, v;
  barcode_cell_centre(0, u, v);
  CHECK(u == Approx(-0.26));
  CHECK(v == Approx(-0.10));
  barcode_cell_centre(5, u, v);
  CHECK(u == Approx(-0.66));
  CHECK(v == Approx(0.10));
}

TEST_CASE("marker transform round trip", "[render][geometry]") {
  double x, y, u, v;
  marker_to_image(100, 50, M_PI / 2, 10, 0.5, 0.2, x, y);
  CHECK(x == Approx(98));  // +y (right) of a robot facing down the image is -x
  CHECK(y == Approx(55));
  image_to_marker(100, 50, M_PI / 2, 10, x, y, u, v);
  CHECK(u == Approx(0.5));
  CHECK(v == Approx(0.2));
}

TEST_CASE("a rendered marker shows heading, handedness and bits as MARKER.md says",
          "[render][geometry]") {
  const double R = 40;
  for (mrt_bayer bayer : {MRT_BAYER_GRBG, MRT_BAYER_RGGB, MRT_BAYER_BGGR, MRT_BAYER_GBRG})
    for (double heading : {0.0, 0.7, M_PI / 2, -2.4, M_PI})
      for (int id : {0, 1, 37, 42, 63}) {
        INFO("bayer " << mrt_bayer_name(bayer) << " heading " << heading << " id " << id);
        SceneSpec s = clean_scene(200, 200, 0);
        s.bayer = bayer;
        s.radius_px = R;
        RobotSpec rb{id, 100.3, 99.6, heading, MRT_COLOR_RED};
        s.robots = {rb};
        RenderedFrame f = render_scene(s);
        REQUIRE(f.width == 200);
        REQUIRE(f.mosaic.size() == 200u * 200u);
        auto at = [&](int x, int y) { return static_cast<int>(f.mosaic[y * 200 + x]); };
        const Rgb white{235, 235, 235}, black{25, 25, 25}, red{220, 40, 40};
        int x, y;
        // Tip of the pentagon lies along the heading; behind the centre and
        // beside the tip is white.
        image_point(rb, R, 0.55, 0, x, y);
        CHECK(at(x, y) == expect(black, bayer, x, y));
        image_point(rb, R, 0.1, 0.6, x, y);
        CHECK(at(x, y) == expect(white, bayer, x, y));
        image_point(rb, R, -0.08, 0, x, y);
        CHECK(at(x, y) == expect(white, bayer, x, y));
        // Ring all round.
        for (int k = 0; k < 12; ++k) {
          image_point(rb, R, 0.92 * std::cos(k * M_PI / 6), 0.92 * std::sin(k * M_PI / 6), x, y);
          CHECK(at(x, y) == expect(red, bayer, x, y));
        }
        // Outside is floor (level 90).
        image_point(rb, R, 1.15, 0.3, x, y);
        CHECK(at(x, y) == 90);
        // Cell of bit b: column c = b % 3 counted from the pentagon, row 0 on
        // the robot's left (v < 0).
        for (int b = 0; b < 6; ++b) {
          int row = b / 3, c = b % 3;
          double u = -0.16 - 0.20 * c - 0.10, v = row == 0 ? -0.10 : 0.10;
          image_point(rb, R, u, v, x, y);
          CHECK(at(x, y) == expect(((id >> b) & 1) ? black : white, bayer, x, y));
        }
      }
}

TEST_CASE("blue rings use the blue colour", "[render][geometry]") {
  SceneSpec s = clean_scene(120, 120, 0);
  s.radius_px = 40;
  s.robots = {{5, 60, 60, 0, MRT_COLOR_BLUE}};
  RenderedFrame f = render_scene(s);
  // GRBG: (x odd, y even) is R, (x even, y odd) is B; ring point (60, 23).
  int x = 60, y = 60 - 38;
  CHECK(bayer_channel(MRT_BAYER_GRBG, x, y) == 1);
  CHECK(f.mosaic[y * 120 + x] == 60);
  CHECK(f.mosaic[y * 120 + x + 1] == 40);    // R site
  CHECK(f.mosaic[(y + 1) * 120 + x] == 220);  // B site
}

TEST_CASE("Bayer sampling and per-camera gain", "[render][bayer]") {
  struct Case {
    mrt_bayer bayer;
    const char* layout;  // colour of (0,0), (1,0), (0,1), (1,1)
  };
  for (Case c : {Case{MRT_BAYER_GRBG, "GRBG"}, Case{MRT_BAYER_RGGB, "RGGB"}, Case{MRT_BAYER_BGGR, "BGGR"},
                 Case{MRT_BAYER_GBRG, "GBRG"}}) {
    INFO(c.layout);
    SceneSpec s = clean_scene(16, 16, 0);
    s.bayer = c.bayer;
    s.camera_gain[1] = 2.0;
    s.camera_gain[2] = 0.5;
    // A rectangle covering the frame gives a flat colour everywhere.
    Distractor d;
    d.kind = Distractor::Rect;
    d.x = d.y = 8;
    d.a = d.b = 40;
    d.r = 100, d.g = 60, d.b_ = 30;
    s.distractors = {d};
    RenderedFrame f = render_scene(s);
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) {
        char ch = c.layout[(y % 2) * 2 + x % 2];
        double v = ch == 'R' ? 100 : ch == 'G' ? 60 : 30;
        int q = (y >= 8) * 2 + (x >= 8);
        v *= q == 1 ? 2.0 : q == 2 ? 0.5 : 1.0;
        CHECK(f.mosaic[y * 16 + x] == static_cast<int>(std::lround(v)));
      }
  }
}

TEST_CASE("bad scenes are refused with a message", "[render]") {
  SceneSpec s = clean_scene(0, 16, 0);
  CHECK_THROWS_WITH(render_scene(s), Catch::Contains("width"));
  s = clean_scene(16, 16, 0);
  // Stored as a C caller would: casting 9 to the enum is itself undefined.
  const int not_a_pattern = 9;
  std::memcpy(&s.bayer, &not_a_pattern, sizeof not_a_pattern);
  CHECK_THROWS_WITH(render_scene(s), Catch::Contains("Bayer"));
  s = clean_scene(16, 16, 0);
  s.robots = {{64, 8, 8, 0, MRT_COLOR_RED}};
  CHECK_THROWS_WITH(render_scene(s), Catch::Contains("id"));
  s = clean_scene(16, 16, 0);
  s.noise_sigma = -1;
  CHECK_THROWS_WITH(render_scene(s), Catch::Contains("noise"));
}

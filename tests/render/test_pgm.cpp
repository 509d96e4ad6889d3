#include <catch2/catch.hpp>

#include "pgm_io.hpp"
#include "test_util.hpp"

using mrt::tools::GrayImage;
using mrt::tools::read_pgm;
using mrt::tools::write_pgm;

TEST_CASE("PGM round trip keeps size and every byte, honouring stride", "[pgm]") {
  mrt_test::ScratchDir dir("pgm");
  const int w = 7, h = 5;
  const size_t stride = 11;
  std::vector<uint8_t> buf(stride * h, 0xEE);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) buf[y * stride + x] = static_cast<uint8_t>(y * 37 + x * 11);
  std::string err;
  REQUIRE(write_pgm(dir.file("a.pgm"), buf.data(), w, h, stride, err));
  GrayImage img;
  REQUIRE(read_pgm(dir.file("a.pgm"), img, err));
  CHECK(img.width == w);
  CHECK(img.height == h);
  REQUIRE(img.pixels.size() == static_cast<size_t>(w * h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) CHECK(img.pixels[y * w + x] == buf[y * stride + x]);
  // No temporary file is left behind next to the result.
  int files = 0;
  for (auto& e : std::filesystem::directory_iterator(dir.path)) (void)e, ++files;
  CHECK(files == 1);
}

TEST_CASE("PGM header comments and whitespace are accepted", "[pgm]") {
  mrt_test::ScratchDir dir("pgmc");
  mrt_test::write_bytes(dir.file("c.pgm"), std::string("P5\n# made by hand\n2 # w\n 2\n#x\n255\n") + "ABCD");
  GrayImage img;
  std::string err;
  REQUIRE(read_pgm(dir.file("c.pgm"), img, err));
  CHECK(img.width == 2);
  CHECK(img.height == 2);
  CHECK(img.pixels == std::vector<uint8_t>{'A', 'B', 'C', 'D'});
}

TEST_CASE("bad PGM files fail with a message and leave the output alone", "[pgm]") {
  mrt_test::ScratchDir dir("pgmbad");
  struct Case {
    const char* name;
    std::string bytes;
    const char* expect;  // substring of the message
  };
  const std::vector<Case> cases = {
      {"empty", "", "magic"},
      {"ascii", "P2\n2 2\n255\n1 2 3 4\n", "P2"},
      {"ppm", std::string("P6\n1 1\n255\n") + "abc", "P6"},
      {"garbage", "hello world", "magic"},
      {"truncated", std::string("P5\n4 4\n255\n") + "abc", "truncated"},
      {"header-cut", "P5\n4 ", "height"},
      {"no-data-sep", "P5\n1 1\n255", "whitespace"},
      {"zero", "P5\n0 4\n255\n", "zero"},
      {"negative", "P5\n-4 4\n255\n", "positive"},
      {"huge", "P5\n100000 100000\n255\n", "limit"},
      {"overflow", "P5\n99999999999999999999 2\n255\n", "large"},
      {"16bit", std::string("P5\n1 1\n65535\n") + "ab", "16-bit"},
      {"maxval", std::string("P5\n1 1\n100\n") + "a", "maxval"},
      {"letters", "P5\nab 2\n255\n", "width"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    mrt_test::write_bytes(dir.file(c.name), c.bytes);
    GrayImage img;
    img.width = 3;
    std::string err;
    CHECK_FALSE(read_pgm(dir.file(c.name), img, err));
    CHECK(err.find(c.expect) != std::string::npos);
    CHECK(img.width == 3);
  }
  GrayImage img;
  std::string err;
  CHECK_FALSE(read_pgm(dir.file("does-not-exist.pgm"), img, err));
  CHECK(err.find("cannot open") != std::string::npos);
}

TEST_CASE("write_pgm rejects bad arguments and unwritable paths", "[pgm]") {
  mrt_test::ScratchDir dir("pgmw");
  std::vector<uint8_t> px(16, 1);
  std::string err;
  CHECK_FALSE(write_pgm(dir.file("a.pgm"), px.data(), 4, 4, 3, err));
  CHECK(err.find("stride") != std::string::npos);
  CHECK_FALSE(write_pgm(dir.file("a.pgm"), px.data(), 0, 4, 4, err));
  CHECK_FALSE(write_pgm(dir.file("a.pgm"), nullptr, 4, 4, 4, err));
  CHECK_FALSE(write_pgm(dir.file("no/such/folder/a.pgm"), px.data(), 4, 4, 4, err));
  CHECK_FALSE(std::filesystem::exists(dir.file("a.pgm")));
}

TEST_CASE("the shared test data frames read as PGM of the truth's size", "[pgm]") {
  const auto p = mrt_test::testdata_dir() / "small16" / "000000.pgm";
  GrayImage img;
  std::string err;
  REQUIRE(read_pgm(p.string(), img, err));
  CHECK(img.width == 1024);
  CHECK(img.height == 1024);
}

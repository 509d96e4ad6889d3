#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "common/pgm_io.hpp"
#include "frame_stream.hpp"
#include "replay_test_util.hpp"
#include "../skip_policy.hpp"

using namespace mrt::replay;
using namespace replay_test;

namespace {

// A frame whose every pixel depends on its position and on `seed`, so a
// mix-up of frames, rows or tiles shows.
std::vector<uint8_t> pattern(int w, int h, int seed) {
  std::vector<uint8_t> p(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      p[static_cast<size_t>(y) * w + x] = static_cast<uint8_t>(x * 7 + y * 13 + seed * 31);
  return p;
}

void write_pattern_pgm(const std::string& path, int w, int h, int seed) {
  std::string err;
  auto p = pattern(w, h, seed);
  REQUIRE(mrt::tools::write_pgm(path, p.data(), w, h, w, err));
}

std::vector<Frame> read_all(FrameStream& s) {
  std::vector<Frame> frames;
  Frame f;
  std::string err;
  for (ReadStatus st; (st = s.next(f, err)) == ReadStatus::kFrame;) frames.push_back(f);
  INFO(err);
  REQUIRE(err.empty());
  return frames;
}

}  // namespace

TEST_CASE("a folder replays its .pgm/.png frames in name order", "[replay][sources]") {
  TempDir d;
  write_pattern_pgm(d / "000002.pgm", 8, 6, 2);
  write_pattern_pgm(d / "000000.pgm", 8, 6, 0);
  std::vector<uint8_t> png_pixels = pattern(8, 6, 1);
  cv::Mat png(6, 8, CV_8UC1, png_pixels.data());
  REQUIRE(cv::imwrite(d / "000001.png", png));
  write_file(d / "notes.txt", "not a frame");
  std::string err;
  auto s = FrameStream::open({d.str()}, false, err);
  REQUIRE(s);
  CHECK(s->frame_count() == std::optional<size_t>(3));
  auto frames = read_all(*s);
  REQUIRE(frames.size() == 3);
  for (int i = 0; i < 3; ++i) {
    CHECK(frames[i].index == static_cast<size_t>(i));
    CHECK(frames[i].parts.size() == 1);
    CHECK(frames[i].arena_width() == 8);
    CHECK(frames[i].arena_height() == 6);
    CHECK(frames[i].parts[0].pixels == pattern(8, 6, i));
  }
  CHECK(frames[0].source == "000000.pgm");
  CHECK(frames[1].source == "000001.png");
  CHECK(frames[2].source == "000002.pgm");
}

TEST_CASE("several inputs are replayed one after the other", "[replay][sources]") {
  TempDir d;
  fs::create_directories(d / "b");
  write_pattern_pgm(d / "b/x.pgm", 4, 4, 5);
  write_pattern_pgm(d / "a.pgm", 4, 4, 6);
  std::string err;
  auto s = FrameStream::open({d / "b", d / "a.pgm"}, false, err);
  REQUIRE(s);
  auto frames = read_all(*s);
  REQUIRE(frames.size() == 2);
  CHECK(frames[0].source == "x.pgm");
  CHECK(frames[1].source == "a.pgm");
  CHECK(frames[1].index == 1);
}

TEST_CASE("inputs that cannot be replayed are refused up front", "[replay][sources]") {
  TempDir d;
  std::string err;
  SECTION("missing") {
    CHECK_FALSE(FrameStream::open({d / "nope"}, false, err));
    CHECK_THAT(err, Catch::Contains("no such file or folder"));
  }
  SECTION("empty folder") {
    fs::create_directories(d / "empty");
    CHECK_FALSE(FrameStream::open({d / "empty"}, false, err));
    CHECK_THAT(err, Catch::Contains("no .pgm or .png frames"));
  }
  SECTION("not a video") {
    write_file(d / "junk.mkv", "this is no matroska file");
    CHECK_FALSE(FrameStream::open({d / "junk.mkv"}, false, err));
    CHECK_THAT(err, Catch::Contains("junk.mkv"));
  }
}

TEST_CASE("bad frames stop the stream with the file's name", "[replay][sources]") {
  TempDir d;
  std::string err;
  Frame f;
  SECTION("garbage PGM") {
    write_pattern_pgm(d / "000000.pgm", 8, 6, 0);
    write_file(d / "000001.pgm", "P5\n8 6\n255\nshort");
    auto s = FrameStream::open({d.str()}, false, err);
    REQUIRE(s);
    REQUIRE(s->next(f, err) == ReadStatus::kFrame);
    CHECK(s->next(f, err) == ReadStatus::kError);
    CHECK_THAT(err, Catch::Contains("000001.pgm"));
  }
  SECTION("size differs from the first frame") {
    write_pattern_pgm(d / "000000.pgm", 8, 6, 0);
    write_pattern_pgm(d / "000001.pgm", 8, 8, 1);
    auto s = FrameStream::open({d.str()}, false, err);
    REQUIRE(s);
    REQUIRE(s->next(f, err) == ReadStatus::kFrame);
    CHECK(s->next(f, err) == ReadStatus::kError);
    CHECK_THAT(
        err, Catch::Contains("000001.pgm") && Catch::Contains("8 x 8") && Catch::Contains("8 x 6"));
  }
  SECTION("colour PNG") {
    cv::Mat bgr(6, 8, CV_8UC3, cv::Scalar(1, 2, 3));
    REQUIRE(cv::imwrite(d / "c.png", bgr));
    auto s = FrameStream::open({d / "c.png"}, false, err);
    REQUIRE(s);
    CHECK(s->next(f, err) == ReadStatus::kError);
    CHECK_THAT(err, Catch::Contains("single-channel"));
  }
}

TEST_CASE("four camera folders become one tiled frame", "[replay][sources]") {
  TempDir d;
  for (int c = 0; c < 4; ++c) {
    fs::create_directories(d / ("cam" + std::to_string(c)));
    for (int i = 0; i < 2; ++i)
      write_pattern_pgm(d / ("cam" + std::to_string(c) + "/00000" + std::to_string(i) + ".pgm"), 6,
                        4, 10 * c + i);
  }
  std::string err;
  auto s = FrameStream::open({d / "cam0", d / "cam1", d / "cam2", d / "cam3"}, true, err);
  REQUIRE(s);
  auto frames = read_all(*s);
  REQUIRE(frames.size() == 2);
  for (int i = 0; i < 2; ++i) {
    REQUIRE(frames[i].tiled());
    CHECK(frames[i].arena_width() == 12);
    CHECK(frames[i].arena_height() == 8);
    CHECK(frames[i].source == "00000" + std::to_string(i) + ".pgm");
    for (int c = 0; c < 4; ++c) CHECK(frames[i].parts[c].pixels == pattern(6, 4, 10 * c + i));
  }
}

TEST_CASE("cameras out of step are an error", "[replay][sources]") {
  TempDir d;
  for (int c = 0; c < 4; ++c) {
    fs::create_directories(d / ("cam" + std::to_string(c)));
    write_pattern_pgm(d / ("cam" + std::to_string(c) + "/000000.pgm"), 6, 4, c);
  }
  write_pattern_pgm(d / "cam2/000001.pgm", 6, 4, 9);
  std::string err;
  auto s = FrameStream::open({d / "cam0", d / "cam1", d / "cam2", d / "cam3"}, true, err);
  REQUIRE(s);
  Frame f;
  REQUIRE(s->next(f, err) == ReadStatus::kFrame);
  CHECK(s->next(f, err) == ReadStatus::kError);
  CHECK_THAT(err,
             Catch::Contains("different frame counts") && Catch::Contains("camera 2 has more"));
}

TEST_CASE("an FFV1 gray video replays its mosaics unchanged", "[replay][sources][video]") {
  TempDir d;
  const std::string video = d / "session.mkv";
  const int w = 64, h = 48;
  {
    cv::VideoWriter wr(video, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 30.0,
                       cv::Size(w, h), false);
    if (!wr.isOpened()) {
      // OpenCV alone decides: no code of ours runs before this.
      MRT_SKIP_OR_FAIL("ffv1", "this OpenCV cannot write FFV1; video input not tested");
    }
    for (int i = 0; i < 3; ++i) {
      std::vector<uint8_t> pixels = pattern(w, h, i);
      wr.write(cv::Mat(h, w, CV_8UC1, pixels.data()));
    }
  }
  std::string err;
  auto s = FrameStream::open({video}, false, err);
  INFO(err);
  REQUIRE(s);
  auto frames = read_all(*s);
  REQUIRE(frames.size() == 3);
  for (int i = 0; i < 3; ++i) {
    CHECK(frames[i].source == "session.mkv/00000" + std::to_string(i));
    CHECK(frames[i].arena_width() == w);
    CHECK(frames[i].parts[0].pixels == pattern(w, h, i));
  }
}

// Inputs besides single images: videos, folders and ground-truth files,
// one row per broken case, each refused with one message naming the file.
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>
#include <opencv2/videoio.hpp>

#include "common/truth_json.hpp"
#include "frame_source.hpp"
#include "replay/replay_test_util.hpp"
#include "skip_policy.hpp"

using namespace replay_test;

TEST_CASE("inputs that hold no frames are refused when opened", "[hardening][files]") {
  TempDir d;
  const struct {
    const char* name;
    const char* path;
    std::string bytes;  // written to path unless it is a folder row
    const char* message_part;
  } rows[] = {
      {"garbage video", "garbage.mkv", std::string(10000, '\x33'), "not a video"},
      {"empty video", "empty.mkv", "", "not a video"},
      {"text file", "notes.txt", "frame list, not frames\n", "not a video"},
  };
  for (const auto& row : rows) {
    INFO("row: " << row.name);
    write_file(d / row.path, row.bytes);
    std::string error;
    auto src = mrt::replay::open_input(d / row.path, error);
    CHECK(src == nullptr);
    CHECK(error.find(row.path) != std::string::npos);
    CHECK(error.find(row.message_part) != std::string::npos);
  }

  const struct {
    const char* name;
    void (*make)(const TempDir&);
    const char* message_part;
  } folders[] = {
      {"empty folder", [](const TempDir& t) { fs::create_directories(t / "f"); }, "no .pgm or .png frames"},
      {"only other files",
       [](const TempDir& t) {
         fs::create_directories(t / "f");
         write_file(t / "f/000000.json", "{}");
         write_file(t / "f/readme.txt", "x");
       },
       "no .pgm or .png frames"},
      {"a folder named like a frame",
       [](const TempDir& t) { fs::create_directories(t / "f/000000.pgm"); }, "no .pgm or .png frames"},
      {"missing", [](const TempDir&) {}, "no such file or folder"},
  };
  for (const auto& row : folders) {
    INFO("row: " << row.name);
    TempDir t;
    row.make(t);
    std::string error;
    CHECK(mrt::replay::open_input(t / "f", error) == nullptr);
    CHECK(error.find(row.message_part) != std::string::npos);
  }
}

TEST_CASE("a truncated video gives whole frames, then an end or an error", "[hardening][files]") {
  TempDir d;
  const std::string video = d / "cut.mkv";
  {
    cv::VideoWriter wr(video, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 30.0,
                       cv::Size(128, 64), false);
    if (!wr.isOpened()) {
      // OpenCV alone decides: no code of ours runs before this.
      MRT_SKIP_OR_FAIL("ffv1", "this OpenCV cannot write FFV1; truncated video not tested");
    }
    cv::Mat m(64, 128, CV_8UC1);
    for (int i = 0; i < 20; ++i) {
      cv::randu(m, 0, 255);
      wr.write(m);
    }
  }
  const std::string bytes = read_file(video);
  write_file(video, bytes.substr(0, bytes.size() * 6 / 10));
  std::string error;
  auto src = mrt::replay::open_input(video, error);
  INFO("open: " << error);
  if (!src) {
    CHECK(error.find("cut.mkv") != std::string::npos);
    return;
  }
  int frames = 0;
  for (;;) {
    std::string name;
    mrt::replay::Mosaic m;
    mrt::replay::ReadStatus s = src->next(name, m, error);
    if (s == mrt::replay::ReadStatus::kEnd) break;
    if (s == mrt::replay::ReadStatus::kError) {
      CHECK(error.find("cut.mkv") != std::string::npos);
      break;
    }
    // Whatever FFmpeg salvages must be a whole frame of the video's size.
    CHECK(m.width == 128);
    CHECK(m.height == 64);
    CHECK(m.pixels.size() == 128u * 64u);
    REQUIRE(++frames <= 20);
  }
  CHECK(frames < 20);
}

TEST_CASE("truth files: one row per file that does not parse", "[hardening][files]") {
  TempDir d;
  const std::string robot = R"({"id": 3, "x": 10, "y": 20, "heading": 0.5})";
  auto truth = [](const std::string& robots) {
    return R"({"width": 64, "height": 64, "bayer": "GRBG", "radius_px": 13, "robots": )" + robots + "}";
  };
  const struct {
    const char* name;
    std::string text;
    const char* message_part;  // "" = must parse
  } rows[] = {
      {"valid", truth("[" + robot + "]"), ""},
      {"empty", "", "not valid JSON"},
      {"garbage", "\x89PNG\r\n", "not valid JSON"},
      {"truncated", truth("[" + robot + "]").substr(0, 40), "not valid JSON"},
      {"an array", "[1, 2, 3]", "not a JSON object"},
      {"width a string", R"({"width": "64"})", "\"width\" is not a number"},
      {"width fractional", R"({"width": 64.5})", "\"width\" must be an integer"},
      {"width huge", R"({"width": 1e300})", "\"width\" must be an integer"},
      {"number overflows double", R"({"width": 1e400})", "not valid JSON"},
      {"NaN literal", R"({"width": NaN})", "not valid JSON"},
      {"unknown bayer", R"({"width": 64, "height": 64, "bayer": "RGB", "radius_px": 13, "robots": []})",
       "unknown \"bayer\""},
      {"negative radius", R"({"width": 64, "height": 64, "bayer": "GRBG", "radius_px": -1, "robots": []})",
       "\"radius_px\" must be positive"},
      {"robots an object", truth("{}"), "non-array \"robots\""},
      {"robot not an object", truth("[7]"), "robot 0"},
      {"robot id 128", truth(R"([{"id": 128, "x": 1, "y": 1, "heading": 0}])"), "robot 0"},
      {"robot id negative", truth(R"([{"id": -1, "x": 1, "y": 1, "heading": 0}])"), "robot 0"},
      {"robot without x", truth(R"([{"id": 1, "y": 1, "heading": 0}])"), "\"x\""},
      {"deep nesting", std::string(100000, '[') + std::string(100000, ']'), "not a JSON object"},
      {"UTF-16 text", std::string("\xff\xfe{\0}\0", 6), "not valid JSON"},
  };
  for (const auto& row : rows) {
    INFO("row: " << row.name);
    const std::string path = d / "t.json";
    write_file(path, row.text);
    mrt::tools::Truth t;
    t.width = -3;
    std::string error;
    const bool ok = mrt::tools::read_truth(path, t, error);
    INFO("error: " << error);
    if (*row.message_part == '\0') {
      CHECK(ok);
      CHECK(t.robots.size() == 1);
      continue;
    }
    CHECK_FALSE(ok);
    CHECK(t.width == -3);
    CHECK(error.find(row.message_part) != std::string::npos);
    CHECK(error.find("t.json") != std::string::npos);
  }
}

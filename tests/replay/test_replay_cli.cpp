// End-to-end: the built mrt-replay on shared/testdata and on broken inputs.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <regex>

#include "common/pgm_io.hpp"
#include "replay_test_util.hpp"
#include "../skip_policy.hpp"

using namespace replay_test;
using nlohmann::json;

namespace {

const char* kFrames[] = {"000000.pgm", "000001.pgm", "000002.pgm", "000003.pgm"};

std::vector<json> json_lines(const std::string& out) {
  std::vector<json> v;
  for (const std::string& l : lines_of(out)) v.push_back(json::parse(l));
  return v;
}

// An error run: the exit status, nothing on stdout, exactly one stderr line.
void check_one_error(const RunResult& r, int status, const std::string& says) {
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == status);
  CHECK(r.out.empty());
  CHECK(lines_of(r.err).size() == 1);
  CHECK_THAT(r.err, Catch::StartsWith("mrt-replay: error: ") && Catch::Contains(says));
}

std::vector<std::string> with_device(std::vector<std::string> args) {
  args.insert(args.begin(), {"--device", test_device()});
  return args;
}

// Renders frames with truth into `dir` with the built mrt-render
// (MRT_RENDER_BIN); false, with the reason in `why`, when that fails.
bool render_frames(const std::string& dir, const std::vector<std::string>& args, std::string& why) {
  const char* bin = std::getenv("MRT_RENDER_BIN");
  if (!bin) {
    why = "MRT_RENDER_BIN is not set";
    return false;
  }
  std::string cmd = shell_quote(bin) + " --out " + shell_quote(dir);
  for (const std::string& a : args) cmd += " " + shell_quote(a);
  cmd += " >/dev/null 2>&1";
  if (std::system(cmd.c_str()) == 0) return true;
  why = "mrt-render failed: " + cmd;
  return false;
}

// Two small frames of 12 robots with rings of 13 px, the nominal radius.
void render_r13(const std::string& dir) {
  std::string why;
  INFO(why);
  REQUIRE(render_frames(dir, {"--frames", "2", "--width", "512", "--height", "512", "--robots", "12",
                              "--radius", "13", "--seed", "3"},
                        why));
}

// Pixels far more blue and green than red: the cyan of --explain's marks,
// anti-aliased into the frame; no robot's mark looks so.
int cyanish_pixels(const cv::Mat& img) {
  int n = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      n += p[0] - p[2] > 40 && p[1] - p[2] > 40;
    }
  return n;
}

// Robots of two runs agree when ids match and centres lie within 0.01 px.
void check_same_robots(const json& a, const json& b) {
  REQUIRE(a["robots"].size() == b["robots"].size());
  for (size_t i = 0; i < a["robots"].size(); ++i) {
    CHECK(a["robots"][i]["id"] == b["robots"][i]["id"]);
    CHECK(a["robots"][i]["x"].get<double>() ==
          Approx(b["robots"][i]["x"].get<double>()).margin(0.01));
    CHECK(a["robots"][i]["y"].get<double>() ==
          Approx(b["robots"][i]["y"].get<double>()).margin(0.01));
  }
}

}  // namespace

TEST_CASE("--help prints the usage and exits 0", "[replay][cli]") {
  RunResult r = run_replay({"--help"});
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("Usage: mrt-replay") && Catch::Contains("[GRBG]"));
  CHECK(r.err.empty());
}

TEST_CASE("command-line mistakes exit 2 with one message", "[replay][cli]") {
  check_one_error(run_replay({"--frobnicate", testdata("small16")}), 2, "--frobnicate");
  check_one_error(run_replay({"--bayer", "RGBG", testdata("small16")}), 2,
                  "GRBG, RGGB, BGGR or GBRG");
  check_one_error(run_replay({}), 2, "no INPUT");
}

TEST_CASE("bad radius options and --explain alone exit 2 naming the option", "[replay][cli]") {
  const std::string in = testdata("small16");
  check_one_error(run_replay({"--radius", "2", in}), 2, "--radius '2': expects a radius in px (4..200), or 0");
  check_one_error(run_replay({"--radius-min", "3", in}), 2, "--radius-min '3'");
  check_one_error(run_replay({"--radius-max", "500", in}), 2, "--radius-max '500'");
  check_one_error(run_replay({"--radius-max", "big", in}), 2, "--radius-max 'big'");
  check_one_error(run_replay({"--radius-min", "20", "--radius-max", "15", in}), 2,
                  "--radius-min 20 is above --radius-max 15");
  check_one_error(run_replay({"--radius", "13", "--radius-min", "14", in}), 2,
                  "--radius 13 lies outside the radius range");
  check_one_error(run_replay({"--explain", in}), 2, "--explain needs --overlay");
}

TEST_CASE("bad inputs exit 1 with one message", "[replay][cli]") {
  TempDir d;
  SECTION("missing folder") {
    check_one_error(run_replay(with_device({d / "nope"})), 1, "no such file or folder");
  }
  SECTION("empty folder") {
    fs::create_directories(d / "empty");
    check_one_error(run_replay(with_device({d / "empty"})), 1, "no .pgm or .png frames");
  }
  SECTION("garbage PGM") {
    fs::create_directories(d / "bad");
    write_file(d / "bad/000000.pgm", "GIF89a definitely not a pgm");
    check_one_error(run_replay(with_device({d / "bad"})), 1, "000000.pgm");
  }
  SECTION("a frame of another size, with --output: no file left behind") {
    fs::create_directories(d / "mixed");
    fs::copy_file(testdata("small16/000000.pgm"), d / "mixed/000000.pgm");
    write_file(d / "mixed/000001.pgm", pgm_bytes(512, 512));
    RunResult r = run_replay(with_device({"--output", d / "poses.json", d / "mixed"}));
    check_one_error(r, 1, "512 x 512");
    CHECK_THAT(r.err, Catch::Contains("000001.pgm") && Catch::Contains("1024 x 1024"));
    CHECK(std::distance(fs::directory_iterator(d.str()), fs::directory_iterator()) == 1);
  }
}

TEST_CASE("small16: one JSON line per frame, in order, scored 100 %", "[replay][cli][accuracy]") {
  TempDir d;
  RunResult r = run_replay(with_device(
      {"--truth", testdata("small16"), "--truth-json", d / "score.json", testdata("small16")}));
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  auto lines = json_lines(r.out);
  REQUIRE(lines.size() == 4);
  for (size_t i = 0; i < 4; ++i) {
    CHECK(lines[i]["frame"] == i);
    CHECK(lines[i]["source"] == kFrames[i]);
    CHECK(lines[i].contains("flags"));
    CHECK(lines[i]["ms"].get<double>() > 0);
    CHECK_FALSE(lines[i]["robots"].empty());
    CHECK(lines[i]["radius_px"].get<double>() == 13.0);
    for (const json& robot : lines[i]["robots"]) {
      for (const char* key : {"id", "x", "y", "heading", "confidence", "radius", "color"})
        CHECK(robot.contains(key));
      CHECK(robot["radius"].get<double>() == Approx(13).margin(0.5));
    }
    // Only reasons that occurred, each a count under the library's name.
    if (lines[i].contains("rejected")) {
      CHECK_FALSE(lines[i]["rejected"].empty());
      for (const auto& [reason, n] : lines[i]["rejected"].items()) {
        INFO(reason);
        CHECK(n.get<int>() > 0);
      }
    }
  }
  CHECK_THAT(r.err, Catch::Contains("robots: 64 found in 4 frames (0 without robots), 0 with unknown ID"));
  CHECK_THAT(r.err, Catch::Contains("rejected clusters: "));
  CHECK_THAT(r.err, !Catch::Contains("most rings were rejected"));
  CHECK_THAT(r.err, Catch::Contains("4 frames in") && Catch::Contains("mean ms per frame") &&
                        Catch::Contains("precision 100.000 %"));
  auto score = json::parse(read_file(d / "score.json"));
  CHECK(score["frames"] == 4);
  CHECK(score["precision"].get<double>() == 100.0);
  CHECK(score["recall"].get<double>() == 100.0);
  CHECK(score["id_accuracy"].get<double>() == 100.0);
  CHECK(score["fp"] == 0);
  CHECK(score["fn"] == 0);
}

TEST_CASE("frames in flight keep input order and give the same poses", "[replay][cli]") {
  // small16 twice: 8 frames dealt to 1 and to 3 trackers at once.
  auto poses_of = [](const std::string& inflight) {
    RunResult r = run_replay(with_device({"--quiet", "--inflight", inflight, "--csv", testdata("small16"),
                                          testdata("small16")}));
    INFO("stderr: " << r.err);
    REQUIRE(r.exit_code == 0);
    return r.out;
  };
  const std::string one = poses_of("1"), three = poses_of("3");
  CHECK(lines_of(one).size() > 8 * 10);
  CHECK(one == three);
}

TEST_CASE("--output --csv --quiet writes rows to the file only", "[replay][cli]") {
  TempDir d;
  RunResult r = run_replay(
      with_device({"--quiet", "--csv", "--output", d / "poses.csv", testdata("small16")}));
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.empty());
  CHECK(r.err.empty());
  auto rows = lines_of(read_file(d / "poses.csv"));
  REQUIRE(rows.size() > 1);
  CHECK(rows[0] == "frame,source,id,x,y,heading,confidence,radius");
  CHECK(rows[1].rfind("0,000000.pgm,", 0) == 0);
  CHECK(rows.back().rfind("3,000003.pgm,", 0) == 0);
}

TEST_CASE("--tiles of four camera folders gives the whole frame's poses", "[replay][cli]") {
  TempDir d;
  std::vector<std::string> cams;
  for (int c = 0; c < 4; ++c) {
    cams.push_back(d / ("cam" + std::to_string(c)));
    fs::create_directories(cams.back());
  }
  for (const char* name : kFrames) {
    mrt::tools::GrayImage img;
    std::string err;
    REQUIRE(mrt::tools::read_pgm(testdata(std::string("small16/") + name), img, err));
    const int tw = img.width / 2, th = img.height / 2;
    for (int c = 0; c < 4; ++c) {
      const uint8_t* origin =
          img.pixels.data() + static_cast<size_t>((c / 2) * th) * img.width + (c % 2) * tw;
      REQUIRE(mrt::tools::write_pgm(cams[c] + "/" + name, origin, tw, th, img.width, err));
    }
  }
  RunResult whole = run_replay(with_device({"--quiet", testdata("small16")}));
  std::vector<std::string> args = {"--quiet",           "--tiles",      "--truth",
                                   testdata("small16"), "--truth-json", d / "score.json"};
  args.insert(args.end(), cams.begin(), cams.end());
  RunResult tiled = run_replay(with_device(args));
  INFO("stderr: " << whole.err << tiled.err);
  REQUIRE(whole.exit_code == 0);
  REQUIRE(tiled.exit_code == 0);
  auto a = json_lines(whole.out), b = json_lines(tiled.out);
  REQUIRE(a.size() == 4);
  REQUIRE(b.size() == 4);
  for (size_t i = 0; i < 4; ++i) {
    CHECK(b[i]["source"] == kFrames[i]);
    check_same_robots(a[i], b[i]);
  }
  auto score = json::parse(read_file(d / "score.json"));
  CHECK(score["recall"].get<double>() == 100.0);
}

TEST_CASE("a lossless video replays like its frames", "[replay][cli][video]") {
  TempDir d;
  const std::string video = d / "session.mkv";
  {
    cv::VideoWriter wr(video, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 30.0,
                       cv::Size(1024, 1024), false);
    if (!wr.isOpened()) {
      // OpenCV alone decides: no code of ours runs before this.
      MRT_SKIP_OR_FAIL("ffv1", "this OpenCV cannot write FFV1; video replay not tested");
    }
    for (const char* name : kFrames) {
      cv::Mat m = cv::imread(testdata(std::string("small16/") + name), cv::IMREAD_UNCHANGED);
      REQUIRE(m.type() == CV_8UC1);
      wr.write(m);
    }
  }
  RunResult frames = run_replay(with_device({"--quiet", testdata("small16")}));
  RunResult vid = run_replay(with_device(
      {"--quiet", "--truth", testdata("small16"), "--truth-json", d / "score.json", video}));
  INFO("stderr: " << frames.err << vid.err);
  REQUIRE(frames.exit_code == 0);
  REQUIRE(vid.exit_code == 0);
  auto a = json_lines(frames.out), b = json_lines(vid.out);
  REQUIRE(b.size() == 4);
  for (size_t i = 0; i < 4; ++i) {
    CHECK(b[i]["source"] == "session.mkv/00000" + std::to_string(i));
    check_same_robots(a[i], b[i]);
  }
  CHECK(json::parse(read_file(d / "score.json"))["frames"] == 4);
}

TEST_CASE("--overlay writes one PNG per frame", "[replay][cli][overlay]") {
  TempDir d;
  RunResult r = run_replay(with_device({"--quiet", "--overlay", d / "ov", testdata("small16")}));
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  for (const char* name : kFrames) {
    cv::Mat img =
        cv::imread(d / ("ov/" + fs::path(name).stem().string() + ".png"), cv::IMREAD_COLOR);
    REQUIRE_FALSE(img.empty());
    CHECK(img.size() == cv::Size(1024, 1024));
  }
}

TEST_CASE("--truth gives what score.py gives on the written poses", "[replay][cli][score]") {
  TempDir d;
  RunResult r = run_replay(
      with_device({"--quiet", "--output", d / "poses.json", "--truth", testdata("small16"),
                   "--truth-json", d / "ours.json", testdata("small16")}));
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  const std::string score_py = testdata("../tools/score.py");
  if (!fs::exists(score_py) || std::system("python3 -c pass >/dev/null 2>&1") != 0) {
    MRT_SKIP_OR_FAIL("score", "no python3 or shared/tools/score.py: comparison not made");
  }
  const std::string cmd = "python3 " + shell_quote(score_py) + " " +
                          shell_quote(testdata("small16")) + " " + shell_quote(d / "poses.json") +
                          " >" + shell_quote(d / "py.json");
  REQUIRE(std::system(cmd.c_str()) == 0);
  json ours = json::parse(read_file(d / "ours.json"));
  json theirs = json::parse(read_file(d / "py.json"));
  CHECK(ours == theirs);
}

TEST_CASE("--radius 9 on rings of 13 px: rejected for their radius, and the summary says so",
          "[replay][cli][diagnosis]") {
  TempDir d;
  render_r13(d / "r13");
  RunResult r = run_replay(with_device({"--radius", "9", d / "r13"}));
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  auto lines = json_lines(r.out);
  REQUIRE(lines.size() == 2);
  for (const json& line : lines) {
    CHECK(line["robots"].empty());
    CHECK(line["radius_px"].get<double>() == 9.0);
    REQUIRE(line.contains("rejected"));
    CHECK(line["rejected"].value("radius out of range", 0) >= 10);
  }
  CHECK_THAT(r.err, Catch::Contains("robots: 0 found in 2 frames (2 without robots)"));
  CHECK_THAT(r.err, Catch::Contains("rejected clusters: ") && Catch::Contains(" radius out of range, "));
  CHECK_THAT(r.err, Catch::Contains("most rings were rejected as \"radius out of range\": fitted radii ") &&
                        Catch::Contains("against the range 6.1..11.2 px from --radius 9: try --radius "));
  // The hint points at the rings' own radius.
  std::smatch m;
  REQUIRE(std::regex_search(r.err, m, std::regex("try --radius ([0-9]+)")));
  CHECK(std::stoi(m[1]) >= 12);
  CHECK(std::stoi(m[1]) <= 14);
  // The cause is the summary's last line.
  CHECK_THAT(lines_of(r.err).back(), Catch::StartsWith("most rings were rejected"));
}

TEST_CASE("--radius 0 on small16 estimates 13 px and finds every robot", "[replay][cli][diagnosis]") {
  TempDir d;
  RunResult r = run_replay(with_device({"--radius", "0", "--truth", testdata("small16"), "--truth-json",
                                        d / "score.json", testdata("small16")}));
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  auto lines = json_lines(r.out);
  REQUIRE(lines.size() == 4);
  for (const json& line : lines) {
    CHECK(line["robots"].size() == 16);
    CHECK(line["radius_px"].get<double>() == Approx(13).margin(0.3));
    CHECK((line["flags"].get<unsigned>() & 0x4u) == 0);  // MRT_FLAG_RADIUS_UNKNOWN
  }
  CHECK_THAT(r.err, Catch::Contains("robots: 64 found in 4 frames"));
  auto score = json::parse(read_file(d / "score.json"));
  CHECK(score["recall"].get<double>() == 100.0);
  CHECK(score["id_accuracy"].get<double>() == 100.0);
}

TEST_CASE("--explain draws the rejected clusters on the overlay", "[replay][cli][overlay]") {
  TempDir d;
  render_r13(d / "r13");
  auto overlay = [&](const std::string& name, bool explain) {
    std::vector<std::string> args = {"--quiet", "--radius", "9", "--overlay", d / name};
    if (explain) args.push_back("--explain");
    args.push_back(d / "r13");
    RunResult r = run_replay(with_device(args));
    INFO("stderr: " << r.err);
    REQUIRE(r.exit_code == 0);
    cv::Mat img = cv::imread(d / (name + "/000000.png"), cv::IMREAD_COLOR);
    REQUIRE_FALSE(img.empty());
    return img;
  };
  const cv::Mat plain = overlay("plain", false), explained = overlay("explained", true);
  REQUIRE(plain.size() == explained.size());
  // Each rejected ring gets a circle and a label: a dozen rings' worth of
  // cyan more than the frame's own (demosaicing leaves a few such pixels).
  CHECK(cyanish_pixels(explained) > cyanish_pixels(plain) + 12 * 40);
  cv::Mat diff;
  cv::absdiff(plain, explained, diff);
  CHECK(cv::countNonZero(diff.reshape(1)) > 12 * 40);
}

#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "common/truth_json.hpp"
#include "overlay_writer.hpp"
#include "pose_writer.hpp"
#include "replay_test_util.hpp"
#include "../skip_policy.hpp"
#include "truth_scoring.hpp"

using namespace mrt::replay;
using namespace replay_test;

namespace {

FrameResult sample_result() {
  FrameResult r;
  r.frame = 7;
  r.source = "000007.pgm";
  r.poses.push_back({812.25f, 100.5f, 1.5708f, 5, MRT_COLOR_RED, 0.93f, 13.25f, NAN, NAN, NAN, -1, 0});
  r.poses.push_back({10.0f, 20.0f, -3.0f, 70, MRT_COLOR_BLUE, 0.25f, 12.5f, NAN, NAN, NAN, -1, 0});
  r.flags = MRT_FLAG_ROBOTS_TRUNCATED;
  r.total_ms = 4.5;
  r.info.radius_px = 13.0f;
  return r;
}

// A pose as the decoder reports an unreadable marker: no ID, no heading.
mrt_pose unreadable_pose(float x, float y) {
  return {x, y, std::nanf(""), MRT_ID_UNKNOWN, MRT_COLOR_RED, 0.2f, 13.0f, NAN, NAN, NAN, -1, 0};
}

}  // namespace

TEST_CASE("a JSON line holds MARKER.md's keys and the extras", "[replay][writers]") {
  const std::string line = format_json_line(sample_result());
  REQUIRE(line.back() == '\n');
  CHECK(line.find('\n') == line.size() - 1);
  auto j = nlohmann::json::parse(line);
  CHECK(j["frame"] == 7);
  CHECK(j["source"] == "000007.pgm");
  CHECK(j["flags"] == MRT_FLAG_ROBOTS_TRUNCATED);
  CHECK(j["ms"].get<double>() == Approx(4.5));
  REQUIRE(j["robots"].size() == 2);
  CHECK(j["robots"][0]["id"] == 5);
  CHECK(j["robots"][0]["x"].get<double>() == Approx(812.25).margin(1e-3));
  CHECK(j["robots"][0]["y"].get<double>() == Approx(100.5).margin(1e-3));
  CHECK(j["robots"][0]["heading"].get<double>() == Approx(1.5708).margin(1e-4));
  CHECK(j["robots"][0]["confidence"].get<double>() == Approx(0.93).margin(1e-3));
  CHECK(j["robots"][0]["color"] == "red");
  CHECK(j["robots"][0]["radius"].get<double>() == Approx(13.25));
  CHECK(j["robots"][1]["id"] == 70);
  CHECK(j["robots"][1]["color"] == "blue");
  CHECK(j["radius_px"].get<double>() == Approx(13.0));
  CHECK_FALSE(j.contains("rejected"));  // nothing rejected: no key
  CHECK_FALSE(j.contains("id_conflicts"));
}

TEST_CASE("a JSON line holds the tracks with --track, and no tracks key without", "[replay][writers]") {
  FrameResult r = sample_result();
  CHECK_FALSE(nlohmann::json::parse(format_json_line(r)).contains("tracks"));
  r.has_tracks = true;
  mrt_track t{};
  t.track = 4;
  t.id = 5;
  t.x = 812.125f;
  t.y = 100.5f;
  t.heading = std::nanf("");
  t.vx = 250.5f;
  t.vy = -20.25f;
  t.omega = 0.5f;
  t.visibility = 0.75f;
  t.confirmed = 1;
  r.tracks.push_back(t);
  auto j = nlohmann::json::parse(format_json_line(r));
  REQUIRE(j["tracks"].size() == 1);
  const auto &k = j["tracks"][0];
  CHECK(k["track"] == 4);
  CHECK(k["id"] == 5);
  CHECK(k["x"].get<double>() == Approx(812.125));
  CHECK(k["y"].get<double>() == Approx(100.5));
  CHECK(k["heading"].is_null());
  CHECK(k["vx"].get<double>() == Approx(250.5));
  CHECK(k["vy"].get<double>() == Approx(-20.25));
  CHECK(k["omega"].get<double>() == Approx(0.5));
  CHECK(k["visibility"].get<double>() == Approx(0.75));
  CHECK(k["confirmed"] == true);
  CHECK(k["color"] == "red");
  // An empty track set is an empty array, not a missing key.
  r.tracks.clear();
  CHECK(nlohmann::json::parse(format_json_line(r))["tracks"].empty());
}

TEST_CASE("a JSON line gives unknown IDs and headings, and rejections per reason", "[replay][writers]") {
  FrameResult r = sample_result();
  r.poses.push_back(unreadable_pose(300, 400));
  r.info.radius_px = 14.637f;  // an estimate
  r.info.rejected[MRT_REJECT_RADIUS] = 3;
  r.info.rejected[MRT_REJECT_NO_RING] = 1;
  auto j = nlohmann::json::parse(format_json_line(r));
  REQUIRE(j["robots"].size() == 3);
  CHECK(j["robots"][2]["id"] == -1);
  CHECK(j["robots"][2]["heading"].is_null());
  CHECK(j["radius_px"].get<double>() == Approx(14.64).margin(1e-9));
  // Only the reasons that occurred, named as the library names them.
  CHECK(j["rejected"] == nlohmann::json({{"radius out of range", 3}, {"no ring", 1}}));

  // Robots whose ID another robot was read as too.
  r.info.id_conflicts = 2;
  CHECK(nlohmann::json::parse(format_json_line(r))["id_conflicts"] == 2);

  FrameResult waiting;  // --radius 0 and no ring seen yet
  waiting.info.flags = MRT_FLAG_RADIUS_UNKNOWN;
  CHECK(nlohmann::json::parse(format_json_line(waiting))["radius_px"].is_null());
}

TEST_CASE("a source name with quotes stays valid JSON", "[replay][writers]") {
  FrameResult r;
  r.source = "od\"d\\name.pgm";
  auto j = nlohmann::json::parse(format_json_line(r));
  CHECK(j["source"] == r.source);
  CHECK(j["robots"].empty());
}

TEST_CASE("CSV gives one row per robot", "[replay][writers]") {
  CHECK(csv_header() == "frame,source,id,x,y,heading,confidence,radius\n");
  auto rows = lines_of(format_csv_rows(sample_result()));
  REQUIRE(rows.size() == 2);
  CHECK(rows[0] == "7,000007.pgm,5,812.250,100.500,1.5708,0.930,13.25");
  CHECK(rows[1] == "7,000007.pgm,70,10.000,20.000,-3.0000,0.250,12.50");
  FrameResult comma;
  comma.source = "a,b.pgm";
  comma.poses.push_back({1, 2, 0, 3, MRT_COLOR_RED, 1, 13, NAN, NAN, NAN, -1, 0});
  CHECK(format_csv_rows(comma).rfind("0,\"a,b.pgm\",3,", 0) == 0);
  FrameResult empty;
  CHECK(format_csv_rows(empty).empty());
}

TEST_CASE("an output file appears complete or not at all", "[replay][writers]") {
  TempDir d;
  const std::string path = d / "poses.json";
  std::string err;
  {
    PoseWriter w;
    REQUIRE(w.open(path, false, err));
    REQUIRE(w.write(sample_result(), err));
    CHECK_FALSE(fs::exists(path));  // only the temporary file so far
    REQUIRE(w.commit(err));
  }
  CHECK(read_file(path) == format_json_line(sample_result()));
  CHECK(std::distance(fs::directory_iterator(d.str()), fs::directory_iterator()) == 1);

  const std::string aborted = d / "aborted.csv";
  {
    PoseWriter w;
    REQUIRE(w.open(aborted, true, err));
    REQUIRE(w.write(sample_result(), err));
  }  // no commit: a failed replay
  CHECK_FALSE(fs::exists(aborted));
  CHECK(std::distance(fs::directory_iterator(d.str()), fs::directory_iterator()) == 1);
}

TEST_CASE("an unwritable output is refused at open", "[replay][writers]") {
  PoseWriter w;
  std::string err;
  CHECK_FALSE(w.open("/nonexistent-dir/poses.json", false, err));
  CHECK_THAT(err, Catch::Contains("/nonexistent-dir/poses.json"));
}

TEST_CASE("truth scoring matches score.py's rules", "[replay][truth]") {
  TempDir d;
  mrt::tools::Truth t;
  t.width = t.height = 100;
  t.radius_px = 10;
  t.robots = {{1, 20, 20, 0.0, MRT_COLOR_RED}, {2, 60, 60, 1.0, MRT_COLOR_RED}};
  std::string err;
  REQUIRE(mrt::tools::write_truth(d / "000000.json", t, err));
  REQUIRE(mrt::tools::write_truth(d / "000001.json", t, err));
  TruthScoring s;
  REQUIRE(s.open(d.str(), err));
  // Frame 0: robot 1 found with the right ID 2 px off, robot 2 with a wrong ID
  // and 0.1 rad off, and one report far from any truth.
  std::vector<mrt_pose> poses = {{22, 20, 0, 1, MRT_COLOR_RED, 1, 10, NAN, NAN, NAN, -1, 0},
                                 {60, 60, 1.1f, 9, MRT_COLOR_RED, 1, 10, NAN, NAN, NAN, -1, 0},
                                 {90, 10, 0, 3, MRT_COLOR_RED, 1, 10, NAN, NAN, NAN, -1, 0}};
  REQUIRE(s.add("000000.pgm", poses, err));
  REQUIRE(s.add("elsewhere.pgm", poses, err));  // no truth: skipped like score.py
  mrt::tools::Summary sum;
  REQUIRE(s.finish(sum, err));  // 000001 never seen: all missed
  CHECK(sum.frames == 2);
  CHECK(sum.tp == 2);
  CHECK(sum.fp == 1);
  CHECK(sum.fn == 2);
  CHECK(sum.precision == Approx(100.0 * (2.0 / 3 + 1.0) / 2));
  CHECK(sum.recall == Approx(50.0));
  CHECK(sum.id_accuracy == Approx(50.0));
  CHECK(sum.pos_rms_px == Approx(std::sqrt(2.0)));
  REQUIRE(sum.heading_rms_deg);
  CHECK(*sum.heading_rms_deg == Approx(0.1 / std::sqrt(2.0) * 180 / M_PI).epsilon(1e-4));

  auto j = nlohmann::json::parse(format_score_json(sum));
  CHECK(j["frames"] == 2);
  CHECK(j["recall"].get<double>() == 50.0);
  CHECK(j["precision"].get<double>() == 83.333);
  for (const char* key : {"label", "pooled_precision", "pooled_recall", "id_accuracy", "pos_rms_px",
                          "heading_rms_deg", "tp", "fp", "fn"})
    CHECK(j.contains(key));
  CHECK_THAT(format_score_text(sum),
             Catch::Contains("recall 50.000 %") && Catch::Contains("ID accuracy 50.000 %"));
  REQUIRE(write_score_json(d / "score.json", sum, err));
  CHECK(read_file(d / "score.json") == format_score_json(sum));
}

TEST_CASE("truth scoring refuses a missing folder and broken truth", "[replay][truth]") {
  TempDir d;
  std::string err;
  TruthScoring missing;
  CHECK_FALSE(missing.open(d / "none", err));
  CHECK_THAT(err, Catch::Contains("none"));
  write_file(d / "000000.json", "{not json");
  TruthScoring s;
  REQUIRE(s.open(d.str(), err));
  CHECK_FALSE(s.add("000000.pgm", {}, err));
  CHECK_FALSE(err.empty());
}

TEST_CASE("OpenCV demosaic codes put red where MARKER.md says", "[replay][overlay]") {
  // A flat red scene sampled through each pattern: only R sites are bright.
  for (mrt_bayer b : {MRT_BAYER_GRBG, MRT_BAYER_RGGB, MRT_BAYER_BGGR, MRT_BAYER_GBRG}) {
    const char* name = mrt_bayer_name(b);
    Frame f;
    f.parts.resize(1);
    f.parts[0].width = f.parts[0].height = 8;
    f.parts[0].pixels.resize(64);
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) {
        const char site = name[(y % 2) * 2 + (x % 2)];
        f.parts[0].pixels[y * 8 + x] = site == 'R' ? 200 : 20;
      }
    cv::Mat bgr = demosaic_frame(f, b);
    const cv::Vec3b px = bgr.at<cv::Vec3b>(4, 4);
    INFO(name << " -> BGR " << int(px[0]) << "," << int(px[1]) << "," << int(px[2]));
    CHECK(px[2] > 150);
    CHECK(px[1] < 60);
    CHECK(px[0] < 60);
  }
}

TEST_CASE("the overlay draws each robot, low confidence in its own colour", "[replay][overlay]") {
  cv::Mat gray(200, 200, CV_8UC3, cv::Scalar(128, 128, 128));
  std::vector<mrt_pose> poses = {{50, 50, 0, 12, MRT_COLOR_RED, 0.9f, 13, NAN, NAN, NAN, -1, 0},
                                 {150, 150, 0, 13, MRT_COLOR_RED, 0.2f, 13, NAN, NAN, NAN, -1, 0}};
  cv::Mat out = draw_overlay(gray, poses, 13, std::nullopt);
  REQUIRE(out.size() == cv::Size(400, 400));  // 200 px blown up 2x
  auto changed_near = [&](int cx, int cy, const cv::Vec3b& colour) {
    int n = 0;
    for (int y = cy - 40; y < cy + 40; ++y)
      for (int x = cx - 40; x < cx + 40; ++x) n += out.at<cv::Vec3b>(y, x) == colour;
    return n;
  };
  // Robot at (50, 50) sits at ~(100, 100) after the 2x zoom.
  CHECK(changed_near(100, 100, cv::Vec3b(60, 220, 60)) > 20);  // ring colour
  CHECK(changed_near(300, 300, cv::Vec3b(255, 0, 255)) > 20);  // low-confidence colour
  CHECK(changed_near(100, 100, cv::Vec3b(255, 0, 255)) == 0);
  // The arrow of heading 0 runs to the right of the centre, not to the left.
  CHECK(changed_near(140, 100, cv::Vec3b(0, 230, 255)) >
        changed_near(60, 100, cv::Vec3b(0, 230, 255)));

  cv::Mat crop = draw_overlay(gray, poses, 13, CropRect{100, 100, 100, 50});
  CHECK(crop.size() == cv::Size(500, 250));  // 5x zoom of 100 x 50
}

namespace {

// Pixels of exactly `colour` in the square of half-side `half` around (cx, cy).
int count_colour(const cv::Mat& img, int cx, int cy, int half, const cv::Vec3b& colour) {
  int n = 0;
  for (int y = std::max(0, cy - half); y < std::min(img.rows, cy + half); ++y)
    for (int x = std::max(0, cx - half); x < std::min(img.cols, cx + half); ++x) n += img.at<cv::Vec3b>(y, x) == colour;
  return n;
}

// Rejections are drawn thin and anti-aliased: their cyan blends with the
// background, so count pixels far more blue and green than red, which no
// robot's colours (green, yellow, magenta, white) are.
int count_cyanish(const cv::Mat& img, int cx, int cy, int half) {
  int n = 0;
  for (int y = std::max(0, cy - half); y < std::min(img.rows, cy + half); ++y)
    for (int x = std::max(0, cx - half); x < std::min(img.cols, cx + half); ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      n += p[0] - p[2] > 40 && p[1] - p[2] > 40;
    }
  return n;
}

const cv::Vec3b kArrow(0, 230, 255), kWhite(255, 255, 255);

}  // namespace

TEST_CASE("the overlay draws no arrow without a heading", "[replay][overlay]") {
  cv::Mat gray(100, 100, CV_8UC3, cv::Scalar(128, 128, 128));
  mrt_pose known = {50, 50, 0, 12, MRT_COLOR_RED, 0.9f, 13, NAN, NAN, NAN, -1, 0};
  mrt_pose no_heading = known;
  no_heading.heading = std::nanf("");
  cv::Mat with_arrow = draw_overlay(gray, {known}, 13, std::nullopt);
  cv::Mat without = draw_overlay(gray, {no_heading}, 13, std::nullopt);
  // 100 px blown up 5x: the robot at ~(252, 252), its ring 65 px out.
  CHECK(count_colour(with_arrow, 252, 252, 120, kArrow) > 20);
  CHECK(count_colour(without, 252, 252, 120, kArrow) == 0);
  CHECK(count_colour(without, 252, 252, 120, kWhite) > 20);  // still labelled
}

TEST_CASE("the overlay labels an unknown ID '?'", "[replay][overlay]") {
  cv::Mat gray(100, 100, CV_8UC3, cv::Scalar(128, 128, 128));
  mrt_pose known = {50, 50, 0, 12, MRT_COLOR_RED, 0.9f, 13, NAN, NAN, NAN, -1, 0};
  mrt_pose unknown = known;
  unknown.id = MRT_ID_UNKNOWN;
  cv::Mat a = draw_overlay(gray, {known}, 13, std::nullopt);
  cv::Mat b = draw_overlay(gray, {unknown}, 13, std::nullopt);
  // Drawn in the same place: the label is the only difference, and "?" is
  // one glyph against "12"'s two.
  const int label_12 = count_colour(a, 252, 252, 200, kWhite), label_q = count_colour(b, 252, 252, 200, kWhite);
  CHECK(label_q > 10);
  CHECK(label_q < label_12);
}

TEST_CASE("the overlay draws rejected clusters in their own colour", "[replay][overlay]") {
  cv::Mat gray(200, 200, CV_8UC3, cv::Scalar(128, 128, 128));
  const std::vector<mrt_pose> robots = {{50, 50, 0, 12, MRT_COLOR_RED, 0.9f, 13, NAN, NAN, NAN, -1, 0}};
  const std::vector<mrt_rejection> rejected = {
      {150, 50, 16.0f, MRT_REJECT_RADIUS, MRT_COLOR_RED},  // a ring fitted, too big
      {50, 150, 0.0f, MRT_REJECT_NO_RING, MRT_COLOR_RED},  // no ring fitted: a cross
  };
  cv::Mat plain = draw_overlay(gray, robots, 13, std::nullopt);
  cv::Mat explained = draw_overlay(gray, robots, 13, std::nullopt, rejected);
  // 2x zoom: the rejections at ~(300, 100) and ~(100, 300).
  CHECK(count_cyanish(plain, 300, 100, 60) == 0);
  CHECK(count_cyanish(explained, 300, 100, 60) > 100);
  CHECK(count_cyanish(explained, 100, 300, 60) > 20);
  // The circle has the fitted radius (32 px here): seen at its right-hand
  // edge, and not inside (the label sits below it).
  CHECK(count_cyanish(explained, 332, 100, 3) > 0);
  CHECK(count_cyanish(explained, 300, 100, 20) == 0);
  // The robot is drawn as before, and never in the rejections' colour.
  CHECK(count_cyanish(explained, 100, 100, 45) == 0);
  CHECK(count_colour(explained, 100, 100, 45, cv::Vec3b(60, 220, 60)) ==
        count_colour(plain, 100, 100, 45, cv::Vec3b(60, 220, 60)));
}

TEST_CASE("an overlay writer draws rejections only with explain", "[replay][overlay]") {
  TempDir d;
  Frame f;
  f.source = "000000.pgm";
  f.parts.resize(1);
  f.parts[0].width = f.parts[0].height = 128;
  f.parts[0].pixels.assign(128 * 128, 100);
  FrameResult r;
  r.info.radius_px = 13;
  r.rejections = {{64, 64, 12.0f, MRT_REJECT_NO_CONTRAST, MRT_COLOR_RED}};
  std::string err;
  for (bool explain : {false, true}) {
    OverlayWriter w;
    const std::string dir = d / (explain ? "explained" : "plain");
    REQUIRE(w.open(dir, MRT_BAYER_GRBG, 0, std::nullopt, explain, err));  // radius 0: the frame's
    REQUIRE(w.write(f, r, err));
    REQUIRE(w.finish(err));
    cv::Mat img = cv::imread(dir + "/000000.png", cv::IMREAD_COLOR);
    REQUIRE_FALSE(img.empty());
    INFO("explain " << explain);
    CHECK((count_cyanish(img, 256, 256, 80) > 0) == explain);
  }
}

TEST_CASE("overlay PNGs are named after their frames", "[replay][overlay]") {
  TempDir d;
  OverlayWriter w;
  std::string err;
  REQUIRE(w.open(d / "ov", MRT_BAYER_GRBG, 13, std::nullopt, false, err));
  Frame f;
  f.source = "video.mkv/000004";
  f.parts.resize(1);
  f.parts[0].width = 64;
  f.parts[0].height = 32;
  f.parts[0].pixels.assign(64 * 32, 100);
  REQUIRE(w.write(f, FrameResult{}, err));
  REQUIRE(w.finish(err));
  cv::Mat img = cv::imread(d / "ov/000004.png", cv::IMREAD_COLOR);
  REQUIRE_FALSE(img.empty());
  CHECK(img.size() == cv::Size(512, 256));
}

TEST_CASE("an overlay video gets every frame", "[replay][overlay][video]") {
  // Decided before the writer runs, by OpenCV alone: a writer that fails
  // where OpenCV itself writes FFV1 is a broken writer, not a missing codec.
  if (!mrt_skip::ffv1_works(true)) MRT_SKIP_OR_FAIL("ffv1", "this OpenCV cannot write colour FFV1");
  TempDir d;
  OverlayWriter w;
  std::string err;
  const std::string path = d / "overlay.mkv";
  REQUIRE(w.open(path, MRT_BAYER_GRBG, 13, std::nullopt, false, err));
  Frame f;
  f.parts.resize(1);
  f.parts[0].width = 64;
  f.parts[0].height = 64;
  f.parts[0].pixels.assign(64 * 64, 90);
  FrameResult r;
  r.poses = {{32, 32, 0, 1, MRT_COLOR_RED, 1, 13, NAN, NAN, NAN, -1, 0}};
  for (int i = 0; i < 3; ++i) {
    INFO("frame " << i << ": " << err);
    REQUIRE(w.write(f, r, err));
  }
  REQUIRE(w.finish(err));
  cv::VideoCapture cap(path, cv::CAP_FFMPEG);
  REQUIRE(cap.isOpened());
  int frames = 0;
  cv::Mat m;
  while (cap.read(m)) {
    CHECK(m.size() == cv::Size(512, 512));
    ++frames;
  }
  CHECK(frames == 3);
}

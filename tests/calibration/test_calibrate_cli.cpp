// mrt-calibrate end to end (issue 12) on the renderer's rig scenes: the
// intrinsics from rendered chessboards within 0.3 % of the true focal
// length, the extrinsics from robots at known field positions (found by
// libmrt by their IDs) good to 2 mm on the marker plane, the rig file
// merged camera by camera; and a table of bad input, each refused with
// exit 2 and one line naming it.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>

#include "../replay/replay_test_util.hpp"
#include "common/rig_file.hpp"
#include "mrt/mrt.h"
#include "common/truth_json.hpp"

namespace {

using replay_test::RunResult;
using replay_test::TempDir;

RunResult run_tool(const char* env, const std::vector<std::string>& args) {
  const char* bin = std::getenv(env);
  RunResult r;
  if (!bin) {
    r.err = std::string(env) + " is not set";
    return r;
  }
  TempDir io;
  std::string cmd = replay_test::shell_quote(bin);
  for (const std::string& a : args) cmd += " " + replay_test::shell_quote(a);
  cmd += " >" + replay_test::shell_quote(io / "out") + " 2>" + replay_test::shell_quote(io / "err") + " </dev/null";
  const int status = std::system(cmd.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = replay_test::read_file(io / "out");
  r.err = replay_test::read_file(io / "err");
  return r;
}

RunResult calibrate(const std::vector<std::string>& args) { return run_tool("MRT_CALIBRATE_BIN", args); }

std::string device() { return replay_test::test_device(); }

// A 2 x 1 rig of 480 x 480 cameras over 2.4 m x 1.2 m (rings of ~14 px),
// 24 robots, and 20 chessboard views per camera (12 leave the focal length
// within 0.15..0.26 % of the truth, too near the 0.3 % asked).
void render_rig(const TempDir& dir) {
  const RunResult r = run_tool("MRT_RENDER_BIN",
                               {"--out", dir.str(), "--rig-cameras", "2x1", "--width", "480", "--height", "480",
                                "--field-mm", "2400x1200", "--overlap-mm", "400", "--robots", "24", "--seed", "5",
                                "--chessboard", "9x6", "--square-mm", "25", "--board-poses", "20"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
}

// The field points the pixel truth's centres land on through `cam` (OpenCV:
// undistortPoints, then the ray met with the marker plane), against the
// field truth: the largest distance in mm.
double worst_field_error_mm(const mrt::tools::CameraCalibration& cam, const mrt::tools::Truth& pixels,
                            const nlohmann::json& field, double plane_mm) {
  const cv::Matx33d k(cam.camera_matrix.data());
  cv::Matx33d r;
  cv::Rodrigues(cv::Vec3d(cam.rvec.data()), r);
  const cv::Vec3d t(cam.tvec.data()), centre = -(r.t() * t);
  double worst = 0;
  for (const auto& p : pixels.robots) {
    std::vector<cv::Point2d> in{{p.x, p.y}}, out;
    cv::undistortPoints(in, out, k, cam.distortion, cv::noArray(), cv::noArray(),
                        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
    const cv::Vec3d d = r.t() * cv::Vec3d(out[0].x, out[0].y, 1);
    const double s = (plane_mm - centre[2]) / d[2];
    const double x = centre[0] + s * d[0], y = centre[1] + s * d[1];
    for (const auto& f : field["robots"])
      if (f["id"] == p.id) worst = std::max(worst, std::hypot(x - f["field"]["x"].get<double>(), y - f["field"]["y"].get<double>()));
  }
  return worst;
}

}  // namespace

TEST_CASE("mrt-calibrate: chessboards -> intrinsics, known robots -> extrinsics, merged camera by camera") {
  TempDir dir;
  render_rig(dir);
  mrt::tools::RigCalibration truth_rig, rig;
  std::string err;
  REQUIRE(mrt::tools::read_rig_file(dir / "rig.yaml", truth_rig, err));
  const std::string out = dir / "calibrated.yaml";
  nlohmann::json field = nlohmann::json::parse(replay_test::read_file(dir / "truth/000000.json"));

  for (int cam = 0; cam < 2; ++cam) {
    const std::string id = std::to_string(cam), folder = dir / ("chessboard/cam" + id);
    RunResult r = calibrate({"intrinsics", "--rig", out, "--camera", id, "--board", "9x6", "--square-mm", "25",
                             "--marker-height-mm", "100", "--marker-radius-mm", "50", folder});
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("reprojection RMS") != std::string::npos);
    std::fputs(r.out.c_str(), stdout);
    CHECK(r.err.find("cover the image poorly") == std::string::npos);  // the poses spread over all 9 parts
    REQUIRE(mrt::tools::read_rig_file(out, rig, err));
    const auto& est = rig.cameras.back();
    const auto& tru = truth_rig.cameras[cam];
    REQUIRE(est.id == cam);
    const double focal_error = std::fabs(est.camera_matrix[0] / tru.camera_matrix[0] - 1);
    std::printf("camera %d: focal error %.4f %%, principal point off by %.3f, %.3f px, k1 %.5f (true %.5f)\n", cam,
                100 * focal_error, est.camera_matrix[2] - tru.camera_matrix[2],
                est.camera_matrix[5] - tru.camera_matrix[5], est.distortion[0], tru.distortion[0]);
    CHECK(focal_error < 0.003);
    CHECK(std::fabs(est.camera_matrix[4] / tru.camera_matrix[4] - 1) < 0.003);
    CHECK(std::fabs(est.camera_matrix[2] - tru.camera_matrix[2]) < 3.0);  // 0.6 % of the image
    CHECK(std::fabs(est.camera_matrix[5] - tru.camera_matrix[5]) < 3.0);
    CHECK(std::fabs(est.distortion[0] - tru.distortion[0]) < 0.01);

    r = calibrate({"extrinsics", "--rig", out, "--camera", id, "--robots", dir / "truth/000000.json", "--image",
                   dir / ("cam" + id + "/000000.pgm"), "--camera-height-mm", "3300", "--device", device()});
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    std::fputs(r.out.c_str(), stdout);
    REQUIRE(mrt::tools::read_rig_file(out, rig, err));
    mrt::tools::Truth pixels;
    REQUIRE(mrt::tools::read_truth(dir / ("cam" + id + "/000000.json"), pixels, err));
    REQUIRE(pixels.robots.size() >= 6);
    // libmrt found every robot wholly in the image (the pixel truth's), by its ID.
    int found = -1, listed = -1;
    REQUIRE(std::sscanf(r.out.c_str(), "camera %*d: %d of %d listed robots found", &found, &listed) == 2);
    CHECK(found == static_cast<int>(pixels.robots.size()));
    CHECK(listed == 24);
    const double worst = worst_field_error_mm(rig.cameras[cam], pixels, field, 100);
    std::printf("camera %d: marker centres back-projected with mrt-calibrate's calibration: worst %.3f mm\n", cam,
                worst);
    CHECK(worst <= 2.0);
  }
  // The first three views hold the board over the top third of the image
  // (the poses go round a 3 x 3 grid): the warning names the rest.
  const RunResult top = calibrate({"intrinsics", "--rig", out, "--camera", "0", "--board", "9x6", "--square-mm", "25",
                                   "--out", dir / "top.yaml", dir / "chessboard/cam0/000000.pgm",
                                   dir / "chessboard/cam0/000001.pgm", dir / "chessboard/cam0/000002.pgm"});
  INFO(top.err);
  CHECK(top.exit_code == 0);
  CHECK(top.err.find("cover the image poorly: few or none in the") != std::string::npos);
  CHECK(top.err.find("bottom-left") != std::string::npos);
  CHECK(top.err.find("bottom-right") != std::string::npos);
  CHECK(top.err.find("top-left") == std::string::npos);
  // Merged: camera 1's runs left camera 0's entry as camera 0's own runs wrote it.
  REQUIRE(rig.cameras.size() == 2);
  mrt::tools::RigCalibration again;
  REQUIRE(calibrate({"extrinsics", "--rig", out, "--camera", "1", "--robots", dir / "truth/000000.json", "--image",
                     dir / "cam1/000000.pgm", "--device", device(), "--out", dir / "again.yaml"})
              .exit_code == 0);  // camera height now from its pose
  REQUIRE(mrt::tools::read_rig_file(dir / "again.yaml", again, err));
  CHECK(again.cameras[0].camera_matrix == rig.cameras[0].camera_matrix);
  CHECK(again.cameras[0].rvec == rig.cameras[0].rvec);
  CHECK(again.cameras[0].tvec == rig.cameras[0].tvec);
}

TEST_CASE("mrt-calibrate: floor points give the pose") {
  TempDir dir;
  const mrt::tools::RigCalibration rig = [] {
    mrt::tools::RigCalibration r;
    r.marker_height_mm = 100;
    r.marker_radius_mm = 50;
    mrt::tools::CameraCalibration c;
    c.id = 3;
    c.image_width = 800;
    c.image_height = 600;
    c.camera_matrix = {700, 0, 401, 0, 700, 298, 0, 0, 1};
    c.distortion = {-0.1, 0.02, 0, 0, 0};
    c.rvec = {3.1, 0.05, -0.02};
    c.tvec = {100, 200, 3000};
    r.cameras.push_back(c);
    return r;
  }();
  std::string err;
  REQUIRE(mrt::tools::write_rig_file(dir / "rig.yaml", rig, err));
  // Floor points (z = 0) projected through the true camera.
  std::vector<cv::Point3d> floor;
  for (double x = -1000; x <= 1000; x += 500)
    for (double y = -600; y <= 600; y += 600) floor.emplace_back(x - 100, y + 200, 0);
  std::vector<cv::Point2d> px;
  const auto& c = rig.cameras[0];
  cv::projectPoints(floor, cv::Vec3d(c.rvec.data()), cv::Vec3d(c.tvec.data()), cv::Matx33d(c.camera_matrix.data()),
                    c.distortion, px);
  nlohmann::json points = nlohmann::json::array();
  for (size_t i = 0; i < floor.size(); ++i)
    points.push_back({{"pixel", {px[i].x, px[i].y}}, {"field", {floor[i].x, floor[i].y}}});
  replay_test::write_file(dir / "points.json", points.dump());
  mrt::tools::RigCalibration moved = rig;
  moved.cameras[0].rvec = {0, 0, 0};
  moved.cameras[0].tvec = {0, 0, 0};
  REQUIRE(mrt::tools::write_rig_file(dir / "moved.yaml", moved, err));
  const RunResult r = calibrate({"extrinsics", "--rig", dir / "moved.yaml", "--camera", "3", "--points", dir / "points.json"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("residual") != std::string::npos);
  mrt::tools::RigCalibration got;
  REQUIRE(mrt::tools::read_rig_file(dir / "moved.yaml", got, err));
  for (int i = 0; i < 3; ++i) {
    CHECK(got.cameras[0].rvec[i] == Approx(c.rvec[i]).margin(1e-6));
    CHECK(got.cameras[0].tvec[i] == Approx(c.tvec[i]).margin(1e-3));
  }
}

TEST_CASE("mrt-calibrate: --help and --version, as every tool") {
  const RunResult help = calibrate({"--help"});
  CHECK(help.exit_code == 0);
  CHECK(help.out.find("usage: mrt-calibrate intrinsics") != std::string::npos);
  const RunResult version = calibrate({"--version"});
  CHECK(version.exit_code == 0);
  // Its own version and the library's it runs with, as the other tools print them.
  CHECK(version.out.rfind(std::string("mrt-calibrate ") + MRT_VERSION_STRING + " (libmrt ", 0) == 0);
}

TEST_CASE("mrt-calibrate: bad input is refused with one line naming it") {
  TempDir dir;
  mrt::tools::RigCalibration rig;
  rig.marker_height_mm = 100;
  rig.marker_radius_mm = 50;
  mrt::tools::CameraCalibration c;
  c.id = 0;
  c.image_width = c.image_height = 64;
  c.camera_matrix = {100, 0, 32, 0, 100, 32, 0, 0, 1};
  c.distortion = {0, 0, 0, 0, 0};
  rig.cameras.push_back(c);
  std::string err;
  REQUIRE(mrt::tools::write_rig_file(dir / "rig.yaml", rig, err));
  const std::string rig_path = dir / "rig.yaml", blank = dir / "blank.pgm", known = dir / "known.json";
  replay_test::write_file(blank, replay_test::pgm_bytes(64, 64));
  replay_test::write_file(dir / "wide.pgm", replay_test::pgm_bytes(96, 64));
  replay_test::write_file(dir / "notes.txt", "x");
  replay_test::write_file(known, R"([{"id": 1, "x": 0, "y": 0}, {"id": 2, "x": 100, "y": 0}])");
  replay_test::write_file(dir / "bad_id.json", R"([{"id": 200, "x": 0, "y": 0}])");
  replay_test::write_file(dir / "twice.json", R"([{"id": 7, "x": 0, "y": 0}, {"id": 7, "x": 5, "y": 0}])");
  replay_test::write_file(dir / "no_y.json", R"([{"id": 7, "x": 0}])");
  replay_test::write_file(dir / "three.json", R"([{"pixel": [1, 2], "field": [0, 0]}, {"pixel": [3, 2], "field": [9, 0]},
                                                   {"pixel": [1, 5], "field": [0, 9]}])");
  replay_test::write_file(dir / "bad_point.json", R"([{"pixel": [1], "field": [0, 0]}])");
  const std::string missing = dir / "missing.pgm";
  struct Case {
    std::vector<std::string> args;
    const char* names;  // what the one line must name
  };
  const std::vector<Case> cases = {
      {{}, "no command"},
      {{"calibrate"}, "unknown command 'calibrate'"},
      {{"intrinsics", "--camera", "0", "--board", "9x6", "--square-mm", "25", blank}, "--rig FILE is required"},
      {{"intrinsics", "--rig", rig_path, "--board", "9x6", "--square-mm", "25", blank}, "--camera ID is required"},
      {{"intrinsics", "--rig", rig_path, "--camera", "0", "--board", "1x6", "--square-mm", "25", blank}, "--board"},
      {{"intrinsics", "--rig", rig_path, "--camera", "0", "--board", "9x6", "--square-mm", "-3", blank}, "--square-mm"},
      {{"intrinsics", "--rig", rig_path, "--camera", "0", "--board", "9x6", "--square-mm", "25"}, "no chessboard images"},
      {{"intrinsics", "--rig", rig_path, "--camera", "0", "--board", "9x6", "--square-mm", "25", missing}, "missing.pgm"},
      {{"intrinsics", "--rig", rig_path, "--camera", "0", "--board", "9x6", "--square-mm", "25", dir / "notes.txt"},
       "notes.txt: not a .pgm"},
      {{"intrinsics", "--rig", rig_path, "--camera", "0", "--board", "9x6", "--square-mm", "25", blank, blank, blank},
       "too few chessboard views: 0 of 3"},
      {{"intrinsics", "--rig", rig_path, "--camera", "0", "--board", "9x6", "--square-mm", "25", blank, dir / "wide.pgm"},
       "wide.pgm: 96 x 64 px"},
      {{"intrinsics", "--rig", dir / "new.yaml", "--camera", "0", "--board", "9x6", "--square-mm", "25", blank},
       "needs --marker-height-mm"},
      {{"intrinsics", "--rig", rig_path, "--camera", "0", "--board", "9x6", "--square-mm", "25", "--bayer", "XYZW", blank},
       "--bayer"},
      {{"extrinsics", "--rig", dir / "none.yaml", "--camera", "0", "--points", dir / "three.json"}, "none.yaml"},
      {{"extrinsics", "--rig", rig_path, "--camera", "4", "--points", dir / "three.json"}, "camera 4 is not in"},
      {{"extrinsics", "--rig", rig_path, "--camera", "0"}, "one of --robots or --points"},
      {{"extrinsics", "--rig", rig_path, "--camera", "0", "--robots", known}, "--robots needs --image"},
      {{"extrinsics", "--rig", rig_path, "--camera", "0", "--robots", dir / "nope.json", "--image", blank,
        "--camera-height-mm", "3000"},
       "nope.json: cannot open"},
      {{"extrinsics", "--rig", rig_path, "--camera", "0", "--robots", dir / "bad_id.json", "--image", blank},
       "[0].id: 200 is outside 0..127"},
      {{"extrinsics", "--rig", rig_path, "--camera", "0", "--robots", dir / "twice.json", "--image", blank},
       "[1].id: 7 is listed twice"},
      {{"extrinsics", "--rig", rig_path, "--camera", "0", "--robots", dir / "no_y.json", "--image", blank},
       "[0].y: missing"},
      {{"extrinsics", "--rig", rig_path, "--camera", "0", "--robots", known, "--image", dir / "wide.pgm",
        "--camera-height-mm", "3000"},
       "wide.pgm: 96 x 64 px, but camera 0"},
      {{"extrinsics", "--rig", rig_path, "--camera", "0", "--robots", known, "--image", blank},
       "--camera-height-mm: needed"},
      {{"extrinsics", "--rig", rig_path, "--camera", "0", "--robots", known, "--image", blank, "--camera-height-mm",
        "50"},
       "above the marker plane"},
      {{"extrinsics", "--rig", rig_path, "--camera", "0", "--robots", known, "--image", blank, "--camera-height-mm",
        "600", "--device", device()},
       "too few robots: 0 of 2 listed robots found"},
      {{"extrinsics", "--rig", rig_path, "--camera", "0", "--points", dir / "three.json"}, "too few points: 3"},
      {{"extrinsics", "--rig", rig_path, "--camera", "0", "--points", dir / "bad_point.json"}, "[0].pixel"},
      {{"extrinsics", "--rig", rig_path, "--camera", "0", "--points", dir / "three.json", "--board", "9x6"},
       "--board: not an option of extrinsics"},
  };
  for (const Case& c : cases) {
    const RunResult r = calibrate(c.args);
    std::string cmd;
    for (const auto& a : c.args) cmd += a + " ";
    INFO(cmd << "\n-> " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(replay_test::lines_of(r.err).size() == 1);
    CHECK(r.err.find(c.names) != std::string::npos);
    CHECK(r.err.find("mrt-calibrate: ") == 0);
  }
  // None of them wrote over the rig file.
  mrt::tools::RigCalibration after;
  REQUIRE(mrt::tools::read_rig_file(rig_path, after, err));
  CHECK(after.cameras[0].camera_matrix == rig.cameras[0].camera_matrix);
}

TEST_CASE("mrt-render: rig options it cannot honour are refused with one line naming them") {
  TempDir dir;
  const std::string rig4 = replay_test::testdata("rig4/rig.yaml");
  struct Case {
    std::vector<std::string> args;
    const char* names;
  };
  const std::vector<Case> cases = {
      {{"--rig-cameras", "2x2", "--optics", "harsh"}, "--optics does not apply to --rig-cameras/--rig"},
      {{"--rig-cameras", "2x2", "--square-mm", "30"}, "--square-mm needs --chessboard"},
      {{"--rig-cameras", "2x2", "--rig", rig4}, "do not go together"},
      {{"--rig", rig4, "--k1", "-0.1"}, "--k1 makes a rig"},
      {{"--overlap-mm", "100"}, "--overlap-mm needs --rig-cameras or --rig"},
      {{"--rig-cameras", "5x4"}, "--rig-cameras wants CxR whole, at most 16 cameras"},
      {{"--rig-cameras", "2x2", "--robots", "129"}, "robots must be 0..128"},
      {{"--rig-cameras", "2x2", "--k1", "-0.5", "--k2", "0"}, "fold the lens over"},
      {{"--rig", dir / "none.yaml"}, "none.yaml"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"--out", dir / "out"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const RunResult r = run_tool("MRT_RENDER_BIN", args);
    INFO(c.names << "\n-> " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(replay_test::lines_of(r.err).size() == 1);
    CHECK(r.err.find(c.names) != std::string::npos);
  }
}

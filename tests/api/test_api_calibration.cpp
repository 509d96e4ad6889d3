// Calibrated cameras through the C API (issue 12): mrt_tracker_set_calibration
// names every bad field, mrt_track_cameras every bad frame; poses of old
// programs keep their size; rig4 (four tilted, distorting, overlapping
// 1024² cameras) is tracked to field millimetres with every robot once,
// robots on camera borders included.
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>

#include "api_fixture.hpp"
#include "pgm_io.hpp"
#include "rig_api.hpp"
#include "rig_file.hpp"

using namespace mrt_test;

namespace {

const char *kCams[4] = {"cam0", "cam1", "cam2", "cam3"};

mrt::tools::RigCalibration rig4_file() {
  mrt::tools::RigCalibration rig;
  std::string err;
  INFO(err);
  REQUIRE(mrt::tools::read_rig_file(testdata("rig4/rig.yaml"), rig, err));
  return rig;
}

struct Rig4Frames {
  std::vector<mrt::tools::GrayImage> images;
  std::vector<const uint8_t *> frames;
  std::vector<size_t> sizes;
};

Rig4Frames rig4_frames(const std::string &name) {
  Rig4Frames f;
  f.images.resize(4);
  for (int c = 0; c < 4; ++c) {
    std::string err;
    INFO(err);
    REQUIRE(mrt::tools::read_pgm(testdata(std::string("rig4/") + kCams[c] + "/" + name + ".pgm"), f.images[c], err));
  }
  for (auto &img : f.images) {
    f.frames.push_back(img.pixels.data());
    f.sizes.push_back(img.pixels.size());
  }
  return f;
}

Tracker camera_tracker(size_t pose_size = sizeof(mrt_pose)) {
  mrt_params p;
  mrt_params_default(&p);
  p.width = 1024;
  p.height = 1024;
  p.pose_size = pose_size;
  return make_tracker(p);
}

// Sets a copy of rig4's calibration changed by `change`; the status and the message.
mrt_status set_changed(mrt_tracker *t, const std::function<void(mrt::tools::RigForApi &)> &change, std::string &msg) {
  mrt::tools::RigForApi api;
  mrt::tools::rig_for_api(rig4_file(), api);
  change(api);
  const mrt_status s = mrt_tracker_set_calibration(t, &api.rig);
  msg = mrt_last_error();
  return s;
}

}  // namespace

TEST_CASE("mrt_tracker_set_calibration names the bad field", "[api][calibration]") {
  Tracker t = camera_tracker();
  mrt::tools::RigForApi good;
  mrt::tools::rig_for_api(rig4_file(), good);
  CHECK(mrt_tracker_set_calibration(nullptr, &good.rig) == MRT_INVALID_VALUE);
  CHECK(mrt_tracker_set_calibration(t.get(), nullptr) == MRT_INVALID_VALUE);
  CHECK(std::string(mrt_last_error()).find("rig is NULL") != std::string::npos);

  struct Case {
    const char *what;
    std::function<void(mrt::tools::RigForApi &)> change;
    mrt_status status;
    const char *named;
  };
  const double nan = std::nan("");
  const std::vector<Case> cases = {
      {"struct zeroed", [](auto &a) { a.rig.struct_size = 0; }, MRT_INVALID_PARAMETER, "struct_size is 0"},
      {"camera stride", [](auto &a) { a.rig.camera_size = 12; }, MRT_INVALID_PARAMETER, "camera_size is 12"},
      {"no camera", [](auto &a) { a.rig.camera_count = 0; }, MRT_INVALID_PARAMETER, "camera_count is 0, must be 1..16"},
      {"17 cameras", [](auto &a) { a.rig.camera_count = 17; }, MRT_INVALID_PARAMETER, "camera_count is 17"},
      {"cameras NULL", [](auto &a) { a.rig.cameras = nullptr; }, MRT_INVALID_VALUE, "cameras is NULL"},
      {"radius 0", [](auto &a) { a.rig.marker_radius_mm = 0; }, MRT_INVALID_PARAMETER, "marker_radius_mm is 0"},
      {"height NaN", [=](auto &a) { a.rig.marker_height_mm = nan; }, MRT_INVALID_PARAMETER, "marker_height_mm is nan"},
      {"fx 0", [](auto &a) { a.cameras[2].camera_matrix[0] = 0; }, MRT_INVALID_PARAMETER,
       "cameras[2].camera_matrix: fx is 0"},
      {"bottom row", [](auto &a) { a.cameras[1].camera_matrix[8] = 2; }, MRT_INVALID_PARAMETER,
       "cameras[1].camera_matrix: must be"},
      {"6 terms", [](auto &a) { a.cameras[1].distortion_count = 6; }, MRT_INVALID_PARAMETER,
       "cameras[1].distortion_count is 6, must be 4, 5 or 8"},
      {"k1 NaN", [=](auto &a) { a.cameras[3].distortion[0] = nan; }, MRT_INVALID_PARAMETER, "cameras[3].distortion"},
      {"tvec inf", [](auto &a) { a.cameras[0].tvec[2] = INFINITY; }, MRT_INVALID_PARAMETER, "cameras[0].tvec"},
      {"rvec NaN", [=](auto &a) { a.cameras[0].rvec[1] = nan; }, MRT_INVALID_PARAMETER, "cameras[0].rvec"},
      {"repeated id", [](auto &a) { a.cameras[3].id = 1; }, MRT_INVALID_PARAMETER,
       "cameras[3].id 1 is another camera's too"},
      {"negative id", [](auto &a) { a.cameras[0].id = -2; }, MRT_INVALID_PARAMETER, "cameras[0].id is -2"},
      {"odd width", [](auto &a) { a.cameras[0].image_width = 1023; }, MRT_INVALID_PARAMETER,
       "cameras[0].image_width is 1023"},
      {"zero height", [](auto &a) { a.cameras[2].image_height = 0; }, MRT_INVALID_PARAMETER,
       "cameras[2].image_height is 0"},
      // Looking up from under the floor: rvec turned by pi about x.
      {"below the plane", [](auto &a) { a.cameras[1].tvec[2] = -a.cameras[1].tvec[2]; }, MRT_INVALID_PARAMETER,
       "cameras[1].rvec, tvec: the camera is at z ="},
      // 50 mm rings at 3 m through a 20000 px lens: 300 px, past the decoder's 200.
      {"rings too large", [](auto &a) { a.cameras[0].camera_matrix[0] = a.cameras[0].camera_matrix[4] = 20000; },
       MRT_INVALID_PARAMETER, "cameras[0] (rings of"},
  };
  for (const Case &c : cases) {
    INFO(c.what);
    std::string msg;
    CHECK(set_changed(t.get(), c.change, msg) == c.status);
    INFO(msg);
    CHECK(msg.find(c.named) != std::string::npos);
  }
  // None of them took: the tracker still has no rig.
  size_t n = 0;
  CHECK(mrt_track_cameras(t.get(), nullptr, nullptr, nullptr, 4, nullptr, 0, &n, nullptr) == MRT_INVALID_VALUE);
  CHECK(std::string(mrt_last_error()).find("no rig calibration") != std::string::npos);
}

TEST_CASE("mrt_track_cameras refuses a wrong camera count and frames that do not fit the calibration",
          "[api][calibration]") {
  Tracker t = camera_tracker();
  mrt::tools::RigForApi api;
  mrt::tools::rig_for_api(rig4_file(), api);
  REQUIRE(mrt_tracker_set_calibration(t.get(), &api.rig) == MRT_SUCCESS);
  const std::vector<uint8_t> frame(1024 * 1024, 0), small(512 * 512, 0);
  std::vector<const uint8_t *> frames(4, frame.data());
  std::vector<size_t> sizes(4, frame.size()), strides(4, 1024);
  std::vector<mrt_pose> poses(256);
  size_t n = 7;
  auto call = [&](size_t count, const size_t *st) {
    n = 7;
    return mrt_track_cameras(t.get(), frames.data(), st, sizes.data(), count, poses.data(), poses.size(), &n, nullptr);
  };
  CHECK(call(3, nullptr) == MRT_INVALID_VALUE);
  CHECK(std::string(mrt_last_error()).find("frame_count is 3 but the rig has 4 cameras") != std::string::npos);
  CHECK(n == 0);
  CHECK(call(5, nullptr) == MRT_INVALID_VALUE);
  // A 512² frame where the calibration says 1024².
  frames[1] = small.data();
  sizes[1] = small.size();
  CHECK(call(4, nullptr) == MRT_INVALID_BUFFER_SIZE);
  CHECK(std::string(mrt_last_error()).find("sizes[1] is 262144 bytes, but frames[1] (camera 1) is 1024 x 1024") !=
        std::string::npos);
  frames[1] = frame.data();
  sizes[1] = frame.size();
  strides[2] = 1000;
  CHECK(call(4, strides.data()) == MRT_INVALID_DIMENSIONS);
  CHECK(std::string(mrt_last_error()).find("strides[2] is 1000") != std::string::npos);
  strides[2] = size_t(1) << 62;  // stride x height would wrap around
  CHECK(call(4, strides.data()) == MRT_INVALID_DIMENSIONS);
  CHECK(std::string(mrt_last_error()).find("too large") != std::string::npos);
  strides[2] = 1000;
  frames[3] = nullptr;
  CHECK(call(4, nullptr) == MRT_INVALID_VALUE);
  CHECK(std::string(mrt_last_error()).find("frames[3] (camera 3) is NULL") != std::string::npos);
  frames[3] = frame.data();
  CHECK(mrt_track_cameras(t.get(), nullptr, nullptr, sizes.data(), 4, poses.data(), poses.size(), &n, nullptr) ==
        MRT_INVALID_VALUE);
  CHECK(mrt_track_cameras(t.get(), frames.data(), nullptr, nullptr, 4, poses.data(), poses.size(), &n, nullptr) ==
        MRT_INVALID_VALUE);
  CHECK(mrt_track_cameras(t.get(), frames.data(), nullptr, sizes.data(), 4, nullptr, 4, &n, nullptr) ==
        MRT_INVALID_VALUE);
  // Blank frames track, to nothing.
  CHECK(call(4, strides.data()) == MRT_INVALID_DIMENSIONS);
  strides[2] = 1024;
  CHECK(call(4, strides.data()) == MRT_SUCCESS);
  CHECK(n == 0);
}

TEST_CASE("rig4 through mrt_track_cameras: field mm, every robot once, border robots found", "[api][calibration]") {
  const mrt::tools::RigCalibration file = rig4_file();
  mrt::tools::RigForApi api;
  mrt::tools::rig_for_api(file, api);
  // An old program's poses (without the field members) next to today's.
  const size_t old_pose_size = offsetof(mrt_pose, field_x);
  Tracker t = camera_tracker(), old = camera_tracker(old_pose_size);
  REQUIRE(mrt_tracker_set_calibration(t.get(), &api.rig) == MRT_SUCCESS);
  REQUIRE(mrt_tracker_set_calibration(old.get(), &api.rig) == MRT_SUCCESS);
  // A failed call later leaves the rig as it was.
  std::string msg;
  REQUIRE(set_changed(t.get(), [](auto &a) { a.rig.camera_count = 0; }, msg) == MRT_INVALID_PARAMETER);

  double sum2 = 0, worst = 0, head2 = 0;
  int matched = 0, border_robots = 0, overlap_robots = 0;
  for (const char *name : {"000000", "000001"}) {
    INFO(name);
    Rig4Frames f = rig4_frames(name);
    std::vector<mrt_pose> poses(512);
    size_t n = 0;
    mrt_frame_info info{};
    mrt_status s = mrt_track_cameras(t.get(), f.frames.data(), nullptr, f.sizes.data(), 4, poses.data(), poses.size(),
                                     &n, &info);
    INFO(mrt_last_error());
    REQUIRE(s == MRT_SUCCESS);
    poses.resize(n);
    CHECK(info.robots == n);

    std::vector<unsigned char> raw(512 * old_pose_size + 64, 0xA5);
    size_t n_old = 0;
    REQUIRE(mrt_track_cameras(old.get(), f.frames.data(), nullptr, f.sizes.data(), 4,
                              reinterpret_cast<mrt_pose *>(raw.data()), 512, &n_old, nullptr) == MRT_SUCCESS);
    CHECK(n_old == n);
    for (size_t i = n_old * old_pose_size; i < raw.size(); ++i) REQUIRE(raw[i] == 0xA5);  // nothing past its poses
    for (size_t i = 0; i < n_old; ++i) {
      mrt_pose o{};
      std::memcpy(&o, raw.data() + i * old_pose_size, old_pose_size);
      CHECK(o.x == poses[i].x);
      CHECK(o.id == poses[i].id);
    }

    std::ifstream in(testdata(std::string("rig4/truth/") + name + ".json"));
    const nlohmann::json truth = nlohmann::json::parse(in);
    const double radius_mm = truth.at("marker_radius_mm").get<double>();
    const double height_mm = truth.at("marker_height_mm").get<double>();
    std::vector<int> hits(n, 0);
    for (const auto &robot : truth.at("robots")) {
      const double gx = robot.at("field").at("x").get<double>(), gy = robot.at("field").at("y").get<double>();
      const double gh = robot.at("field").at("heading").get<double>();
      // Cut by a camera's border: its ring crosses that image's edge.
      bool cut = false;
      for (const auto &cam : file.cameras) {
        std::vector<cv::Point2d> px;
        cv::projectPoints(std::vector<cv::Point3d>{{gx, gy, height_mm}}, cv::Vec3d(cam.rvec.data()),
                          cv::Vec3d(cam.tvec.data()), cv::Matx33d(cam.camera_matrix.data()), cam.distortion, px);
        const double r = 14, x = px[0].x, y = px[0].y;
        const bool inside = x > -r && y > -r && x < cam.image_width - 1 + r && y < cam.image_height - 1 + r;
        const bool whole = x > r && y > r && x < cam.image_width - 1 - r && y < cam.image_height - 1 - r;
        cut |= inside && !whole;
      }
      border_robots += cut;
      int found = 0;
      for (size_t i = 0; i < n; ++i) {
        const double d = std::hypot(poses[i].field_x - gx, poses[i].field_y - gy);
        if (d > 0.5 * radius_mm) continue;
        ++found;
        ++hits[i];
        ++matched;
        sum2 += d * d;
        worst = std::max(worst, d);
        const double e = std::remainder(double(poses[i].field_heading) - gh, 2 * M_PI);
        head2 += e * e;
        CHECK(poses[i].id == robot.at("id").get<int>());
        overlap_robots += (poses[i].camera_mask & (poses[i].camera_mask - 1)) != 0;
      }
      INFO("truth robot " << robot.at("id") << " at " << gx << ", " << gy << (cut ? " (cut by a border)" : ""));
      CHECK(found == 1);
    }
    for (size_t i = 0; i < n; ++i) {
      INFO("pose " << i << " at " << poses[i].field_x << ", " << poses[i].field_y);
      CHECK(hits[i] == 1);  // no duplicate, no false robot
      CHECK(poses[i].camera >= 0);
      CHECK(poses[i].camera <= 3);
    }
    CHECK(info.overlap_merged > 0);
  }
  const double rms = std::sqrt(sum2 / matched), heading_rms_deg = std::sqrt(head2 / matched) * 180 / M_PI;
  INFO("field rms " << rms << " mm, max " << worst << " mm, heading rms " << heading_rms_deg << " deg over " << matched
                    << " robots, " << border_robots << " cut by a border, " << overlap_robots << " in overlaps");
  CHECK(matched == 128);
  CHECK(border_robots > 0);
  CHECK(overlap_robots > 0);
  CHECK(rms <= 1.0);
  CHECK(worst <= 3.0);
  CHECK(heading_rms_deg <= 0.5);
}

// unique_ids across cameras: one robot's ring copied from camera 0's image
// into an empty spot of camera 3's (a view camera 0 does not share), so two
// cameras read one ID at two places of the field. With unique_ids neither
// keeps it (id_conflicts counts both); with repeating IDs both do; every
// other robot keeps its ID either way.
TEST_CASE("mrt_track_cameras: an ID two cameras read at two places is kept by neither with unique_ids",
          "[api][calibration]") {
  mrt::tools::RigForApi api;
  mrt::tools::rig_for_api(rig4_file(), api);
  auto track = [&](Rig4Frames &f, int unique_ids, mrt_frame_info &info) {
    mrt_params p;
    mrt_params_default(&p);
    p.width = 1024;
    p.height = 1024;
    p.unique_ids = unique_ids;
    Tracker t = make_tracker(p);
    REQUIRE(mrt_tracker_set_calibration(t.get(), &api.rig) == MRT_SUCCESS);
    std::vector<mrt_pose> poses(512);
    size_t n = 0;
    info = mrt_frame_info{};
    const mrt_status s = mrt_track_cameras(t.get(), f.frames.data(), nullptr, f.sizes.data(), 4, poses.data(),
                                           poses.size(), &n, &info);
    INFO(mrt_last_error());
    REQUIRE(s == MRT_SUCCESS);
    poses.resize(n);
    return poses;
  };
  Rig4Frames f = rig4_frames("000000");
  mrt_frame_info base_info{};
  const std::vector<mrt_pose> base = track(f, 1, base_info);
  REQUIRE(base.size() == 64);
  // Camera 0's robot: seen by camera 0 alone, well inside its image, with an ID.
  const float margin = 80;
  const mrt_pose *source = nullptr;
  for (const mrt_pose &p : base)
    if (p.camera_mask == 1u && p.id >= 0 && p.x > margin && p.y > margin && p.x < 1024 - margin &&
        p.y < 1024 - margin) {
      source = &p;
      break;
    }
  REQUIRE(source != nullptr);
  const int copied_id = source->id;
  // Where camera 3 sees no ring: every robot it sees (camera_mask bit 3, at
  // the pixel the fusion kept only when camera 3 reports it, so its own
  // rings come from its image alone, tracked as one camera).
  mrt_params single;
  mrt_params_default(&single);
  single.width = 1024;
  single.height = 1024;
  Tracker cam3 = make_tracker(single);
  std::vector<mrt_pose> own(512);
  size_t own_n = 0;
  REQUIRE(mrt_track_frame(cam3.get(), f.frames[3], f.sizes[3], own.data(), own.size(), &own_n, nullptr) ==
          MRT_SUCCESS);
  own.resize(own_n);
  int spot_x = -1, spot_y = -1;
  for (int y = 200; y <= 824 && spot_x < 0; y += 16)
    for (int x = 200; x <= 824 && spot_x < 0; x += 16) {
      bool clear = true;
      for (const mrt_pose &p : own) clear = clear && std::hypot(p.x - x, p.y - y) > 8 * p.radius;
      if (clear) spot_x = x, spot_y = y;
    }
  REQUIRE(spot_x >= 0);
  // The patch: the ring and its surroundings, moved by an even offset so
  // the Bayer mosaic lines up.
  const int half = int(std::ceil(2.2 * source->radius));
  const int sx = int(std::lround(source->x)) & ~1, sy = int(std::lround(source->y)) & ~1;
  const int dx = (spot_x & ~1) - sx, dy = (spot_y & ~1) - sy;
  for (int y = sy - half; y <= sy + half; ++y)
    for (int x = sx - half; x <= sx + half; ++x)
      f.images[3].pixels[size_t(y + dy) * 1024 + size_t(x + dx)] = f.images[0].pixels[size_t(y) * 1024 + size_t(x)];
  const float copy_x = source->x + float(dx), copy_y = source->y + float(dy);
  INFO("robot " << copied_id << " at " << source->x << ", " << source->y << " in camera 0, copied to " << copy_x
                << ", " << copy_y << " in camera 3");

  for (int unique_ids : {1, 0}) {
    INFO("unique_ids " << unique_ids);
    Rig4Frames unchanged = rig4_frames("000000");
    mrt_frame_info info{}, before_info{};
    const std::vector<mrt_pose> before = track(unchanged, unique_ids, before_info);
    const std::vector<mrt_pose> poses = track(f, unique_ids, info);
    REQUIRE(poses.size() == 65);
    int original = 0, copy = 0;
    for (const mrt_pose &p : poses) {
      if (p.camera_mask == 1u && std::hypot(p.x - source->x, p.y - source->y) < 1) {
        ++original;
        CHECK(p.id == (unique_ids ? MRT_ID_UNKNOWN : copied_id));
        continue;
      }
      if (p.camera_mask == 8u && std::hypot(p.x - copy_x, p.y - copy_y) < 1) {
        ++copy;
        CHECK(p.id == (unique_ids ? MRT_ID_UNKNOWN : copied_id));
        continue;
      }
      // Every other robot as before the copy.
      bool same = false;
      for (const mrt_pose &b : before)
        same = same || (std::hypot(b.field_x - p.field_x, b.field_y - p.field_y) < 0.01f && b.id == p.id);
      INFO("pose id " << p.id << " at " << p.field_x << ", " << p.field_y);
      CHECK(same);
    }
    CHECK(original == 1);
    CHECK(copy == 1);
    CHECK(info.id_conflicts == before_info.id_conflicts + (unique_ids ? 2u : 0u));
  }
}

TEST_CASE("uncalibrated poses carry no field pose and camera -1", "[api][calibration]") {
  mrt::tools::GrayImage img;
  std::string err;
  REQUIRE(mrt::tools::read_pgm(testdata("small16/000000.pgm"), img, err));
  mrt_params p;
  mrt_params_default(&p);
  p.width = img.width;
  p.height = img.height;
  Tracker t = make_tracker(p);
  const std::vector<mrt_pose> poses = track(t.get(), img.pixels);
  REQUIRE(!poses.empty());
  for (const mrt_pose &pose : poses) {
    CHECK(std::isnan(pose.field_x));
    CHECK(std::isnan(pose.field_y));
    CHECK(std::isnan(pose.field_heading));
    CHECK(pose.camera == -1);
    CHECK(pose.camera_mask == 0u);
  }
}

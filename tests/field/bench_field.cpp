// Not a test: what the field mapping costs (issue 12: <= 2 us per robot,
// and a frame rate within 5 % of the uncalibrated one).
//
//   bench_field [REPS [DEVICE]]   (default 200, "pocl"; DEVICE "none": mapping only)
//
// 1. Mapping: every robot of rig4's frame 000000 as each camera sees it
//    (pixel truth camK/000000.json: 64 robots, 92 sightings), mapped to the
//    field (FieldCamera::map, both points undistorted) and the overlaps
//    fused (fuse_sightings), REPS times: us per sighting and per robot.
// 2. Frame rate: rig4's two frames tracked REPS / 10 times each way on one
//    device: mrt_track_cameras (calibrated, each camera its own view)
//    against mrt_track_tiles (the same four frames as one 2048² mosaic,
//    no calibration), median ms per frame and their ratio.
// One JSON line. Under callgrind (valgrind --tool=callgrind bench_field
// 100 none) the mapping's instruction counts do not drift with the load.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "field/field_camera.hpp"
#include "field/overlap_fusion.hpp"
#include "mrt/mrt.h"
#include "pgm_io.hpp"
#include "rig_api.hpp"
#include "rig_file.hpp"

namespace {

using Clock = std::chrono::steady_clock;

std::string testdata(const std::string &rel) {
  const char *root = std::getenv("MRT_TESTDATA");
  return std::string(root ? root : "../shared/testdata") + "/" + rel;
}

mrt::field::FieldCamera field_camera(const mrt::tools::RigCalibration &rig, size_t i) {
  const auto &c = rig.cameras[i];
  mrt::field::FieldCamera f;
  f.id = c.id;
  f.width = c.image_width;
  f.height = c.image_height;
  f.lens.fx = c.camera_matrix[0];
  f.lens.cx = c.camera_matrix[2];
  f.lens.fy = c.camera_matrix[4];
  f.lens.cy = c.camera_matrix[5];
  std::vector<double> d = c.distortion;
  d.resize(8, 0.0);
  f.lens.k1 = d[0], f.lens.k2 = d[1], f.lens.p1 = d[2], f.lens.p2 = d[3];
  f.lens.k3 = d[4], f.lens.k4 = d[5], f.lens.k5 = d[6], f.lens.k6 = d[7];
  f.placement = mrt::field::CameraPlacement::from_rvec_tvec(c.rvec, c.tvec);
  f.marker_plane_z = rig.marker_height_mm;
  f.marker_radius_mm = rig.marker_radius_mm;
  return f;
}

nlohmann::json stages(const mrt_timings &t) {
  return {{"upload", t.upload_ms}, {"segment", t.segment_ms}, {"sobel", t.sobel_ms},   {"detect", t.detect_ms},
          {"compact", t.compact_ms}, {"readback", t.readback_ms}, {"cluster", t.cluster_ms}, {"decode", t.decode_ms},
          {"total", t.total_ms}};
}

// CPU time of the whole process (PoCL's and the decode threads included),
// ms: on a machine shared with other work, less noisy than wall time.
double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

int fail(const std::string &what, mrt_status s) {
  std::fprintf(stderr, "bench_field: %s: %s: %s\n", what.c_str(), mrt_status_string(s), mrt_last_error());
  return 1;
}

}  // namespace

int main(int argc, char **argv) {
  const int reps = argc > 1 ? std::atoi(argv[1]) : 200;
  const std::string device = argc > 2 ? argv[2] : "pocl";
  if (reps < 1) {
    std::fprintf(stderr, "usage: bench_field [REPS [DEVICE|none]]\n");
    return 2;
  }
  mrt::tools::RigCalibration rig;
  std::string err;
  if (!mrt::tools::read_rig_file(testdata("rig4/rig.yaml"), rig, err)) {
    std::fprintf(stderr, "bench_field: %s\n", err.c_str());
    return 1;
  }
  // 1. The mapping and the fusion alone.
  struct Seen {
    size_t camera;
    double x, y, heading;
  };
  std::vector<Seen> seen;
  std::vector<mrt::field::FieldCamera> cameras;
  for (size_t c = 0; c < rig.cameras.size(); ++c) {
    cameras.push_back(field_camera(rig, c));
    std::ifstream in(testdata("rig4/cam" + std::to_string(c) + "/000000.json"));
    const nlohmann::json truth = nlohmann::json::parse(in);
    for (const auto &r : truth.at("robots"))
      seen.push_back({c, r.at("x").get<double>(), r.at("y").get<double>(), r.at("heading").get<double>()});
  }
  const mrt::field::FieldConfig config;
  std::vector<mrt::field::Sighting> sightings(seen.size());
  size_t robots = 0;
  double checksum = 0, fuse_us = 0;
  const auto t0 = Clock::now();
  for (int rep = 0; rep < reps; ++rep) {
    for (size_t i = 0; i < seen.size(); ++i) {
      const auto &cam = cameras[seen[i].camera];
      const auto f = cam.map({seen[i].x, seen[i].y}, seen[i].heading, 13.0, config);
      sightings[i] = {int(seen[i].camera), f.x, f.y, f.heading, 0, 1.0,
                      mrt::field::sighting_weight(cam.border_distance({seen[i].x, seen[i].y}), 13.0, 1.0, config)};
    }
    const auto t_fuse_start = Clock::now();
    const auto t_fuse = mrt::field::fuse_sightings(sightings, rig.marker_radius_mm, config);
    fuse_us += std::chrono::duration<double, std::micro>(Clock::now() - t_fuse_start).count();
    robots = t_fuse.size();
    checksum += t_fuse.empty() ? 0 : t_fuse[0].x;
  }
  const double mapping_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / reps;

  nlohmann::json out = {{"sightings", seen.size()},
                        {"robots", robots},
                        {"mapping_and_fusion_us_per_frame", mapping_us},
                        {"us_per_sighting", mapping_us / double(seen.size())},
                        {"us_per_robot", mapping_us / double(robots)},
                        {"fusion_us_per_frame", fuse_us / reps},
                        {"checksum", checksum}};
  if (device != "none") {
    // 2. Frame rate, calibrated against the uncalibrated 2 x 2 mosaic.
    std::vector<std::vector<mrt::tools::GrayImage>> frames(2, std::vector<mrt::tools::GrayImage>(4));
    for (int f = 0; f < 2; ++f)
      for (int c = 0; c < 4; ++c)
        if (!mrt::tools::read_pgm(testdata("rig4/cam" + std::to_string(c) + "/00000" + std::to_string(f) + ".pgm"),
                                  frames[f][c], err)) {
          std::fprintf(stderr, "bench_field: %s\n", err.c_str());
          return 1;
        }
    mrt_context *ctx = nullptr;
    mrt_status s = mrt_context_create(device.c_str(), &ctx);
    if (s != MRT_SUCCESS) return fail("context " + device, s);
    mrt_params p;
    mrt_params_default(&p);
    p.width = 2048;
    p.height = 2048;
    mrt_tracker *tiles = nullptr, *calibrated = nullptr;
    if ((s = mrt_tracker_create(ctx, &p, &tiles)) != MRT_SUCCESS) return fail("tiles tracker", s);
    p.width = p.height = 1024;
    if ((s = mrt_tracker_create(ctx, &p, &calibrated)) != MRT_SUCCESS) return fail("camera tracker", s);
    mrt::tools::RigForApi api;
    mrt::tools::rig_for_api(rig, api);
    if ((s = mrt_tracker_set_calibration(calibrated, &api.rig)) != MRT_SUCCESS) return fail("calibration", s);
    std::vector<mrt_pose> poses(1024);
    std::vector<double> ms_tiles, ms_cameras, cpu_tiles, cpu_cameras;
    size_t n_tiles = 0, n_cameras = 0;
    const int runs = std::max(2, reps / 10);
    for (int run = -1; run < runs; ++run)  // run -1 warms both up (kernel compiles)
      for (int f = 0; f < 2; ++f) {
        const uint8_t *ptr[4];
        size_t sizes[4];
        for (int c = 0; c < 4; ++c) {
          ptr[c] = frames[f][c].pixels.data();
          sizes[c] = frames[f][c].pixels.size();
        }
        double c0 = cpu_ms();
        auto t = Clock::now();
        if ((s = mrt_track_tiles(tiles, ptr, 1024, sizes[0], poses.data(), poses.size(), &n_tiles, nullptr)) != MRT_SUCCESS)
          return fail("mrt_track_tiles", s);
        const double a = std::chrono::duration<double, std::milli>(Clock::now() - t).count();
        const double ca = cpu_ms() - c0;
        c0 = cpu_ms();
        t = Clock::now();
        if ((s = mrt_track_cameras(calibrated, ptr, nullptr, sizes, 4, poses.data(), poses.size(), &n_cameras,
                                   nullptr)) != MRT_SUCCESS)
          return fail("mrt_track_cameras", s);
        const double b = std::chrono::duration<double, std::milli>(Clock::now() - t).count();
        const double cb = cpu_ms() - c0;
        if (run >= 0) {
          ms_tiles.push_back(a);
          ms_cameras.push_back(b);
          cpu_tiles.push_back(ca);
          cpu_cameras.push_back(cb);
        }
      }
    // The last frame's stages (the calibrated ones summed over the cameras).
    mrt_timings tt{}, tc{};
    mrt_tracker_timings(tiles, &tt);
    mrt_tracker_timings(calibrated, &tc);
    out["tiles_last_stages_ms"] = stages(tt);
    out["calibrated_last_stages_ms"] = stages(tc);
    out["device"] = mrt_context_device_name(ctx);
    out["frames_timed"] = ms_tiles.size();
    out["tiles_median_ms"] = median(ms_tiles);
    out["tiles_poses"] = n_tiles;
    out["calibrated_median_ms"] = median(ms_cameras);
    out["calibrated_poses"] = n_cameras;
    out["calibrated_over_tiles"] = median(ms_cameras) / median(ms_tiles);
    out["tiles_median_cpu_ms"] = median(cpu_tiles);
    out["calibrated_median_cpu_ms"] = median(cpu_cameras);
    out["calibrated_over_tiles_cpu"] = median(cpu_cameras) / median(cpu_tiles);
    mrt_tracker_destroy(tiles);
    mrt_tracker_destroy(calibrated);
    mrt_context_destroy(ctx);
  }
  std::printf("%s\n", out.dump().c_str());
  return 0;
}

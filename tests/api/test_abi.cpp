// An ABI that can grow (issue 14): structs from an older header, smaller
// than today's, still work; sizes that cannot be a header's are refused,
// naming the field. tests/api/test_abi_c.c checks the same header from C.
#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

#include "api_fixture.hpp"
#include "pgm_io.hpp"

using namespace mrt_test;

namespace {

// mrt_pose and mrt_frame_info as an older mrt.h had them: without the
// fields added since (radius; ids_by_elimination and after).
struct OldPose {
  float x, y, heading;
  int id;
  mrt_color color;
  float confidence;
};
constexpr size_t kOldFrameInfoSize = offsetof(mrt_frame_info, ids_by_elimination);
// mrt_params without the white balance fields.
constexpr size_t kOldParamsSize = offsetof(mrt_params, white_balance);

mrt::tools::GrayImage small16_frame(mrt_params &p) {
  mrt::tools::GrayImage img;
  std::string err;
  REQUIRE(mrt::tools::read_pgm(testdata("small16/000000.pgm"), img, err));
  mrt_params_default(&p);
  p.width = img.width;
  p.height = img.height;
  return img;
}

mrt_status create(const mrt_params &p) {
  mrt_tracker *t = nullptr;
  const mrt_status s = mrt_tracker_create(shared_context(), &p, &t);
  mrt_tracker_destroy(t);
  return s;
}

}  // namespace

TEST_CASE("version macros are the library's, MRT_CHECK_VERSION compares", "[abi]") {
  int major = -1, minor = -1, patch = -1;
  mrt_version(&major, &minor, &patch);
  CHECK(major == MRT_VERSION_MAJOR);
  CHECK(minor == MRT_VERSION_MINOR);
  CHECK(patch == MRT_VERSION_PATCH);
  CHECK(std::string(mrt_version_string()) == MRT_VERSION_STRING);
  CHECK(MRT_CHECK_VERSION(MRT_VERSION_MAJOR, MRT_VERSION_MINOR, MRT_VERSION_PATCH));
  CHECK(MRT_CHECK_VERSION(MRT_VERSION_MAJOR, 0, 0));
  CHECK_FALSE(MRT_CHECK_VERSION(MRT_VERSION_MAJOR, MRT_VERSION_MINOR, MRT_VERSION_PATCH + 1));
  CHECK_FALSE(MRT_CHECK_VERSION(MRT_VERSION_MAJOR, MRT_VERSION_MINOR + 1, 0));
  CHECK_FALSE(MRT_CHECK_VERSION(MRT_VERSION_MAJOR + 1, 0, 0));
}

TEST_CASE("mrt_params_default records the caller's struct sizes", "[abi]") {
  mrt_params p;
  std::memset(&p, 0xAB, sizeof p);
  mrt_params_default(&p);
  CHECK(p.struct_size == sizeof(mrt_params));
  CHECK(p.pose_size == sizeof(mrt_pose));
  CHECK(p.frame_info_size == sizeof(mrt_frame_info));
  CHECK(p.rejection_size == sizeof(mrt_rejection));
  CHECK(p.timings_size == sizeof(mrt_timings));
  // An older header's smaller struct: only its bytes are written.
  std::vector<unsigned char> old(sizeof(mrt_params), 0xCD);
  mrt_params_default_sized(reinterpret_cast<mrt_params *>(old.data()), kOldParamsSize);
  for (size_t i = kOldParamsSize; i < old.size(); ++i) REQUIRE(old[i] == 0xCD);
  mrt_params head;
  std::memcpy(&head, old.data(), kOldParamsSize);
  CHECK(head.struct_size == kOldParamsSize);
  CHECK(head.radius_px == 13.0f);
  mrt_params_default_sized(nullptr, sizeof(mrt_params));  // does nothing
}

TEST_CASE("structs of an older header track a real frame as today's do", "[abi]") {
  mrt_params p;
  const mrt::tools::GrayImage img = small16_frame(p);
  Tracker now = make_tracker(p);
  mrt_frame_info want_info{};
  const std::vector<mrt_pose> want = track(now.get(), img.pixels, &want_info);
  REQUIRE(want.size() == 16);

  // An old program's params: struct_size ends before white_balance, and
  // what lies past it in memory is not its struct (garbage here): the
  // library takes the defaults there.
  std::vector<unsigned char> raw(sizeof(mrt_params), 0xEE);
  mrt_params old_head = p;
  old_head.struct_size = kOldParamsSize;
  old_head.pose_size = sizeof(OldPose);
  old_head.frame_info_size = kOldFrameInfoSize;
  std::memcpy(raw.data(), &old_head, kOldParamsSize);
  mrt_tracker *t = nullptr;
  const mrt_status s = mrt_tracker_create(shared_context(), reinterpret_cast<const mrt_params *>(raw.data()), &t);
  INFO(mrt_last_error());
  REQUIRE(s == MRT_SUCCESS);
  Tracker old(t, mrt_tracker_destroy);

  // One element more than capacity, and the frame info's tail: the library
  // must write neither.
  std::vector<OldPose> poses(want.size() + 1);
  std::memset(poses.data(), 0x5A, poses.size() * sizeof(OldPose));
  std::vector<unsigned char> info(sizeof(mrt_frame_info), 0x5A);
  size_t n = 0;
  REQUIRE(mrt_track_frame(old.get(), img.pixels.data(), img.pixels.size(), reinterpret_cast<mrt_pose *>(poses.data()),
                          want.size(), &n, reinterpret_cast<mrt_frame_info *>(info.data())) == MRT_SUCCESS);
  REQUIRE(n == want.size());
  for (size_t i = 0; i < n; ++i) {
    CHECK(poses[i].id == want[i].id);
    CHECK(poses[i].x == want[i].x);
    CHECK(poses[i].y == want[i].y);
    CHECK(poses[i].heading == want[i].heading);
    CHECK(poses[i].confidence == want[i].confidence);
  }
  const unsigned char *past = reinterpret_cast<const unsigned char *>(&poses[n]);
  for (size_t b = 0; b < sizeof(OldPose); ++b) REQUIRE(past[b] == 0x5A);
  for (size_t b = kOldFrameInfoSize; b < info.size(); ++b) REQUIRE(info[b] == 0x5A);
  mrt_frame_info got_info;
  std::memcpy(&got_info, info.data(), kOldFrameInfoSize);
  CHECK(got_info.robots == want_info.robots);
  CHECK(got_info.candidates == want_info.candidates);
  CHECK(got_info.radius_median_px == want_info.radius_median_px);

  // 1.1's mrt_tracker_collect writes the old structs' sizes as well.
  std::memset(poses.data(), 0x5A, poses.size() * sizeof(OldPose));
  std::fill(info.begin(), info.end(), 0x5A);
  REQUIRE(mrt_tracker_submit(old.get(), img.pixels.data(), img.pixels.size()) == MRT_SUCCESS);
  REQUIRE(mrt_tracker_collect(old.get(), reinterpret_cast<mrt_pose *>(poses.data()), want.size(), &n,
                              reinterpret_cast<mrt_frame_info *>(info.data())) == MRT_SUCCESS);
  REQUIRE(n == want.size());
  for (size_t i = 0; i < n; ++i) {
    CHECK(poses[i].id == want[i].id);
    CHECK(poses[i].x == want[i].x);
  }
  for (size_t b = 0; b < sizeof(OldPose); ++b) REQUIRE(past[b] == 0x5A);
  for (size_t b = kOldFrameInfoSize; b < info.size(); ++b) REQUIRE(info[b] == 0x5A);

  // Timings and rejections of an old struct size: only that much is written.
  mrt_params q = p;
  q.timings_size = offsetof(mrt_timings, total_ms);
  q.rejection_size = offsetof(mrt_rejection, reason);
  Tracker short_out = make_tracker(q);
  std::vector<uint8_t> clutter = img.pixels;
  track(short_out.get(), clutter);
  std::vector<unsigned char> tm(sizeof(mrt_timings), 0x77);
  REQUIRE(mrt_tracker_timings(short_out.get(), reinterpret_cast<mrt_timings *>(tm.data())) == MRT_SUCCESS);
  for (size_t b = q.timings_size; b < tm.size(); ++b) REQUIRE(tm[b] == 0x77);
  size_t rejected = 0;
  const mrt_status asked = mrt_tracker_rejections(short_out.get(), nullptr, 0, &rejected);
  REQUIRE((asked == MRT_SUCCESS || asked == MRT_CAPACITY_TOO_SMALL));
  std::vector<unsigned char> rej((rejected + 1) * q.rejection_size, 0x77);
  REQUIRE(mrt_tracker_rejections(short_out.get(), reinterpret_cast<mrt_rejection *>(rej.data()), rejected,
                                 &rejected) == MRT_SUCCESS);
  for (size_t b = rejected * q.rejection_size; b < rej.size(); ++b) REQUIRE(rej[b] == 0x77);
}

TEST_CASE("struct sizes no header can have are refused, naming the field", "[abi]") {
  mrt_params p;
  mrt_params_default(&p);
  p.width = 256;
  p.height = 128;
  auto refused = [&](const mrt_params &q, const char *field) {
    CHECK(create(q) == MRT_INVALID_PARAMETER);
    CHECK(std::string(mrt_last_error()).find(field) != std::string::npos);
  };
  mrt_params q = p;
  q.struct_size = 0;  // zeroed by hand, not from mrt_params_default
  refused(q, "struct_size");
  q.struct_size = sizeof(mrt_params) + 8;  // a newer header's
  refused(q, "newer mrt.h");
  q.struct_size = MRT_PARAMS_MIN_SIZE - 4;
  refused(q, "struct_size");
  q.struct_size = kOldParamsSize + 2;
  refused(q, "struct_size");
  q = p;
  q.pose_size = 3;
  refused(q, "pose_size");
  q = p;
  q.frame_info_size = sizeof(mrt_frame_info) + 4;
  refused(q, "frame_info_size");
  q = p;
  q.rejection_size = 0;
  refused(q, "rejection_size");
  q = p;
  q.timings_size = size_t(-1);
  refused(q, "timings_size");
  q = p;
  q.struct_size = MRT_PARAMS_MIN_SIZE;  // only width and height: everything else its default
  CHECK(create(q) == MRT_SUCCESS);
}

// mrt_tracker_submit / mrt_tracker_collect (issue 14, item 4): frames in
// flight come back in order with the poses, info, rejections of tracking
// them one at a time; every call out of order has its own status and
// leaves the pipeline as it was; destroy with frames in flight is clean
// (the api suite runs under ASan in CI).
#include <string>
#include <vector>

#include "async_fixture.hpp"
#include "mrt/mrt_cl.h"

using namespace mrt_test;

namespace {

struct Collected {
  std::vector<mrt_pose> poses;
  mrt_frame_info info{};
  std::vector<mrt_rejection> rejections;
};

std::vector<mrt_rejection> rejections_of(mrt_tracker *t) {
  size_t n = 0;
  (void)mrt_tracker_rejections(t, nullptr, 0, &n);
  std::vector<mrt_rejection> r(n);
  REQUIRE(mrt_tracker_rejections(t, r.data(), r.size(), &n) == MRT_SUCCESS);
  return r;
}

Collected collect(mrt_tracker *t) {
  Collected c;
  c.poses.resize(4096);
  size_t n = 0;
  const mrt_status s = mrt_tracker_collect(t, c.poses.data(), c.poses.size(), &n, &c.info);
  INFO(mrt_last_error());
  REQUIRE(s == MRT_SUCCESS);
  c.poses.resize(n);
  c.rejections = rejections_of(t);
  return c;
}

Collected one_at_a_time(mrt_tracker *t, const std::vector<uint8_t> &frame) {
  Collected c;
  c.poses = track(t, frame, &c.info);
  c.rejections = rejections_of(t);
  return c;
}

void submit(mrt_tracker *t, const std::vector<uint8_t> &frame) {
  const mrt_status s = mrt_tracker_submit(t, frame.data(), frame.size());
  INFO(mrt_last_error());
  REQUIRE(s == MRT_SUCCESS);
}

void require_same(const Collected &a, const Collected &b) {
  require_same_poses(a.poses, b.poses);
  CHECK(a.info.candidates == b.info.candidates);
  CHECK(a.info.clusters == b.info.clusters);
  CHECK(a.info.robots == b.info.robots);
  CHECK(a.info.unknown_ids == b.info.unknown_ids);
  CHECK(a.info.flags == b.info.flags);
  CHECK(a.info.radius_px == b.info.radius_px);
  for (int r = 0; r < MRT_REJECT_REASONS; ++r) CHECK(a.info.rejected[r] == b.info.rejected[r]);
  REQUIRE(a.rejections.size() == b.rejections.size());
  for (size_t i = 0; i < a.rejections.size(); ++i) {
    CHECK(a.rejections[i].x == b.rejections[i].x);
    CHECK(a.rejections[i].reason == b.rejections[i].reason);
  }
}

// small16's frames (three times over, 12 frames) with two in flight, against
// the same frames one at a time on a second tracker. Each frame lies in one
// of two grab buffers, refilled only once the frame it held was collected
// (the frame is read in place until then).
void check_two_in_flight(mrt_tracker *t, mrt_tracker *reference) {
  const auto &frames = small16_frames();
  const size_t n = 3 * frames.size();
  std::vector<uint8_t> grab[MRT_PIPELINE_DEPTH];
  auto submit_grabbed = [&](size_t i) {
    std::vector<uint8_t> &buffer = grab[i % MRT_PIPELINE_DEPTH];
    buffer = frames[i % frames.size()].pixels;
    submit(t, buffer);
  };
  submit_grabbed(0);
  for (size_t i = 0; i < n; ++i) {
    INFO("frame " << i);
    if (i + 1 < n) submit_grabbed(i + 1);
    const Collected got = collect(t);
    mrt_timings tm{};
    REQUIRE(mrt_tracker_timings(t, &tm) == MRT_SUCCESS);
    CHECK(tm.total_ms >= tm.decode_ms);
    require_same(got, one_at_a_time(reference, frames[i % frames.size()].pixels));
  }
}

}  // namespace

TEST_CASE("submit/collect: two frames in flight give the one-at-a-time poses in order", "[async]") {
  const mrt_params p = small16_params();
  Tracker t = make_tracker(p), reference = make_tracker(p);
  check_two_in_flight(t.get(), reference.get());
  // One in flight at a time works as well, and one-frame calls work again
  // once the pipeline is empty.
  const auto &f = small16_frames()[1];
  submit(t.get(), f.pixels);
  require_same(collect(t.get()), one_at_a_time(reference.get(), f.pixels));
  require_same(one_at_a_time(t.get(), f.pixels), one_at_a_time(reference.get(), f.pixels));
}

TEST_CASE("submit/collect on the caller's queue, shared by the two frames in flight", "[async][interop]") {
  cl_platform_id platform = nullptr;
  cl_device_id device = nullptr;
  mrt_context *own = shared_context();
  (void)own;
  // The shared context's device, as an embedder holding it would pass it.
  cl_uint np = 0;
  REQUIRE(clGetPlatformIDs(0, nullptr, &np) == CL_SUCCESS);
  std::vector<cl_platform_id> platforms(np);
  REQUIRE(clGetPlatformIDs(np, platforms.data(), nullptr) == CL_SUCCESS);
  for (cl_platform_id pl : platforms) {
    char name[256] = {};
    clGetPlatformInfo(pl, CL_PLATFORM_NAME, sizeof(name) - 1, name, nullptr);
    if (std::string(name).find("Portable Computing Language") != std::string::npos &&
        clGetDeviceIDs(pl, CL_DEVICE_TYPE_ALL, 1, &device, nullptr) == CL_SUCCESS) {
      platform = pl;
      break;
    }
  }
  REQUIRE(device);
  cl_int err = CL_SUCCESS;
  const cl_context_properties cp[] = {CL_CONTEXT_PLATFORM, cl_context_properties(platform), 0};
  cl_context context = clCreateContext(cp, 1, &device, nullptr, nullptr, &err);
  REQUIRE(err == CL_SUCCESS);
  cl_command_queue queue = clCreateCommandQueue(context, device, CL_QUEUE_PROFILING_ENABLE, &err);
  REQUIRE(err == CL_SUCCESS);
  mrt_context *ctx = nullptr;
  REQUIRE(mrt_context_create_from_cl(context, device, queue, &ctx) == MRT_SUCCESS);
  const mrt_params p = small16_params();
  mrt_tracker *t = nullptr;
  REQUIRE(mrt_tracker_create(ctx, &p, &t) == MRT_SUCCESS);
  mrt_context_destroy(ctx);
  Tracker tracker(t, mrt_tracker_destroy), reference = make_tracker(p);
  check_two_in_flight(tracker.get(), reference.get());
  tracker.reset();
  clReleaseCommandQueue(queue);
  clReleaseContext(context);
}

TEST_CASE("submit/collect out of order: each has its status and changes nothing", "[async]") {
  const auto &frames = small16_frames();
  const mrt_params p = small16_params();
  Tracker t = make_tracker(p), reference = make_tracker(p);
  std::vector<mrt_pose> poses(4096);
  size_t n = 99;
  CHECK(mrt_tracker_collect(t.get(), poses.data(), poses.size(), &n, nullptr) == MRT_PIPELINE_EMPTY);
  CHECK(std::string(mrt_last_error()).find("no frame submitted") != std::string::npos);
  CHECK(n == 0);
  CHECK(std::string(mrt_status_string(MRT_PIPELINE_EMPTY)).find("MRT_PIPELINE_EMPTY") == 0);
  submit(t.get(), frames[0].pixels);
  submit(t.get(), frames[1].pixels);
  CHECK(mrt_tracker_submit(t.get(), frames[2].pixels.data(), frames[2].pixels.size()) == MRT_PIPELINE_FULL);
  CHECK(std::string(mrt_last_error()).find("2 frames in flight") != std::string::npos);
  CHECK(mrt_track_frame(t.get(), frames[2].pixels.data(), frames[2].pixels.size(), poses.data(), poses.size(), &n,
                        nullptr) == MRT_FRAMES_IN_FLIGHT);
  CHECK(std::string(mrt_last_error()).find("mrt_track_frame: 2 submitted") != std::string::npos);
  CHECK(mrt_tracker_warm_up(t.get()) == MRT_FRAMES_IN_FLIGHT);
  const uint8_t *tiles[4] = {frames[2].pixels.data(), frames[2].pixels.data(), frames[2].pixels.data(),
                             frames[2].pixels.data()};
  CHECK(mrt_track_tiles(t.get(), tiles, 512, frames[2].pixels.size(), poses.data(), poses.size(), &n, nullptr) ==
        MRT_FRAMES_IN_FLIGHT);
  // Bad arguments: refused before anything is queued.
  CHECK(mrt_tracker_submit(nullptr, frames[2].pixels.data(), frames[2].pixels.size()) == MRT_INVALID_VALUE);
  CHECK(mrt_tracker_collect(t.get(), poses.data(), poses.size(), nullptr, nullptr) == MRT_INVALID_VALUE);
  CHECK(mrt_tracker_collect(t.get(), nullptr, 4, &n, nullptr) == MRT_INVALID_VALUE);
  // A pose array too small keeps the frame at the head: the next collect
  // reports it again, whole.
  const Collected want0 = one_at_a_time(reference.get(), frames[0].pixels);
  REQUIRE(want0.poses.size() > 1);
  CHECK(mrt_tracker_collect(t.get(), poses.data(), 1, &n, nullptr) == MRT_CAPACITY_TOO_SMALL);
  CHECK(n == want0.poses.size());
  require_same(collect(t.get()), want0);
  require_same(collect(t.get()), one_at_a_time(reference.get(), frames[1].pixels));
  CHECK(mrt_tracker_collect(t.get(), poses.data(), poses.size(), &n, nullptr) == MRT_PIPELINE_EMPTY);
  // A frame too small for the tracker.
  CHECK(mrt_tracker_submit(t.get(), frames[0].pixels.data(), 1000) == MRT_INVALID_BUFFER_SIZE);
  CHECK(mrt_tracker_collect(t.get(), poses.data(), poses.size(), &n, nullptr) == MRT_PIPELINE_EMPTY);
}

TEST_CASE("submit/collect: destroy with frames in flight, radius estimated at submit", "[async]") {
  const auto &frames = small16_frames();
  mrt_params p = small16_params();
  {
    // Destroyed with two frames on the device (ASan: no use after free).
    Tracker t = make_tracker(p);
    submit(t.get(), frames[0].pixels);
    submit(t.get(), frames[1].pixels);
  }
  {
    // One collected, one left.
    Tracker t = make_tracker(p);
    submit(t.get(), frames[0].pixels);
    submit(t.get(), frames[1].pixels);
    (void)collect(t.get());
  }
  // radius_px = 0: the first frame is tracked at submit, later ones overlap.
  p.radius_px = 0;
  Tracker t = make_tracker(p), reference = make_tracker(p);
  submit(t.get(), frames[0].pixels);
  submit(t.get(), frames[1].pixels);
  require_same(collect(t.get()), one_at_a_time(reference.get(), frames[0].pixels));
  submit(t.get(), frames[2].pixels);
  require_same(collect(t.get()), one_at_a_time(reference.get(), frames[1].pixels));
  require_same(collect(t.get()), one_at_a_time(reference.get(), frames[2].pixels));
}

TEST_CASE("candidate lists longer than the readback's first guess come back whole", "[async][readback]") {
  // A low vote threshold: far more candidates than ReadbackPolicy's first
  // guess (4096 entries), so the first frame reads the rest of its list
  // after the count, and the next ones read it in one go.
  const auto &frames = small16_frames();
  mrt_params p = small16_params();
  p.vote_threshold = 4;
  Tracker t = make_tracker(p);
  const Collected first = one_at_a_time(t.get(), frames[0].pixels);
  INFO("candidates " << first.info.candidates);
  REQUIRE(first.info.candidates > 4096);
  REQUIRE(first.info.candidates <= uint32_t(p.max_candidates));
  require_same(one_at_a_time(t.get(), frames[0].pixels), first);
  submit(t.get(), frames[0].pixels);
  require_same(collect(t.get()), first);
}

// OpenCL interop (issue 14, item 4; mrt_cl.h): an mrt context on a
// cl_context, device and queue the test makes itself, as an embedder that
// already uses OpenCL would, tracks small16 exactly as mrt_context_create's
// does; frames in a cl_mem give the poses of the same frames from host
// memory; every bad handle, offset and size is refused naming it.
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "async_fixture.hpp"
#include "mrt/mrt_cl.h"

using namespace mrt_test;

namespace {

// PoCL's CPU device, found the way an embedder finds its device.
struct PoclDevice {
  cl_platform_id platform = nullptr;
  cl_device_id device = nullptr;
};

PoclDevice find_pocl() {
  cl_uint n = 0;
  REQUIRE(clGetPlatformIDs(0, nullptr, &n) == CL_SUCCESS);
  std::vector<cl_platform_id> platforms(n);
  REQUIRE(clGetPlatformIDs(n, platforms.data(), nullptr) == CL_SUCCESS);
  for (cl_platform_id p : platforms) {
    char name[256] = {};
    clGetPlatformInfo(p, CL_PLATFORM_NAME, sizeof(name) - 1, name, nullptr);
    if (std::string(name).find("Portable Computing Language") == std::string::npos) continue;
    cl_device_id d = nullptr;
    if (clGetDeviceIDs(p, CL_DEVICE_TYPE_ALL, 1, &d, nullptr) == CL_SUCCESS) return {p, d};
  }
  FAIL("no PoCL device");
  return {};
}

// The caller's objects, released at the end of the test as an embedder
// releases its own.
struct CallerCl {
  PoclDevice pocl = find_pocl();
  cl_context context = nullptr;
  cl_command_queue queue = nullptr;

  explicit CallerCl(cl_command_queue_properties props = CL_QUEUE_PROFILING_ENABLE) {
    cl_int err = CL_SUCCESS;
    const cl_context_properties cp[] = {CL_CONTEXT_PLATFORM, cl_context_properties(pocl.platform), 0};
    context = clCreateContext(cp, 1, &pocl.device, nullptr, nullptr, &err);
    REQUIRE(err == CL_SUCCESS);
    queue = clCreateCommandQueue(context, pocl.device, props, &err);
    REQUIRE(err == CL_SUCCESS);
  }
  ~CallerCl() {
    clReleaseCommandQueue(queue);
    clReleaseContext(context);
  }
  cl_uint context_refs() const {
    cl_uint n = 0;
    clGetContextInfo(context, CL_CONTEXT_REFERENCE_COUNT, sizeof(n), &n, nullptr);
    return n;
  }
  cl_uint queue_refs() const {
    cl_uint n = 0;
    clGetCommandQueueInfo(queue, CL_QUEUE_REFERENCE_COUNT, sizeof(n), &n, nullptr);
    return n;
  }
  // The context's count once PoCL is done with it: a finished command's
  // event drops its references to the context in PoCL's own worker thread,
  // which may run a moment after the host-side release returned (seen with
  // another test process loading the cores). Waits for `expected` up to
  // 5 s; a reference still held after that is a leak.
  cl_uint context_refs_settled(cl_uint expected) const {
    for (int i = 0; i < 500 && context_refs() != expected; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return context_refs();
  }
};

using Context = std::unique_ptr<mrt_context, void (*)(mrt_context *)>;

Context context_from(const CallerCl &cl, bool with_queue) {
  mrt_context *c = nullptr;
  const mrt_status s = mrt_context_create_from_cl(cl.context, cl.pocl.device, with_queue ? cl.queue : nullptr, &c);
  INFO(mrt_last_error());
  REQUIRE(s == MRT_SUCCESS);
  return Context(c, mrt_context_destroy);
}

Tracker tracker_on(mrt_context *ctx, const mrt_params &p) {
  mrt_tracker *t = nullptr;
  const mrt_status s = mrt_tracker_create(ctx, &p, &t);
  INFO(mrt_last_error());
  REQUIRE(s == MRT_SUCCESS);
  return Tracker(t, mrt_tracker_destroy);
}

std::vector<mrt_pose> track_cl(mrt_tracker *t, cl_mem buffer, size_t offset) {
  std::vector<mrt_pose> poses(4096);
  size_t n = 0;
  const mrt_status s = mrt_track_frame_cl(t, buffer, offset, poses.data(), poses.size(), &n, nullptr);
  INFO(mrt_last_error());
  REQUIRE(s == MRT_SUCCESS);
  poses.resize(n);
  return poses;
}

void check_fails(mrt_status got, mrt_status want, const std::string &names) {
  INFO(mrt_last_error());
  CHECK(got == want);
  CHECK(std::string(mrt_last_error()).find(names) != std::string::npos);
}

}  // namespace

TEST_CASE("mrt_context_create_from_cl: the caller's context and queue track as mrt_context_create's",
          "[interop]") {
  const auto &frames = small16_frames();
  const mrt_params p = small16_params();
  Tracker reference = make_tracker(p);
  for (const bool with_queue : {true, false}) {
    INFO("with the caller's queue: " << with_queue);
    CallerCl cl;
    const cl_uint context_refs = cl.context_refs(), queue_refs = cl.queue_refs();
    Context ctx = context_from(cl, with_queue);
    CHECK(cl.context_refs() > context_refs);  // retained
    CHECK(std::string(mrt_context_device_name(ctx.get())).find("Portable Computing Language") == 0);
    Tracker t = tracker_on(ctx.get(), p);
    // The context handle may go first, as with mrt_context_create.
    ctx.reset();
    REQUIRE(mrt_tracker_warm_up(t.get()) == MRT_SUCCESS);
    for (const auto &f : frames) require_same_poses(track(t.get(), f.pixels), track(reference.get(), f.pixels));
    mrt_timings tm{};
    REQUIRE(mrt_tracker_timings(t.get(), &tm) == MRT_SUCCESS);
    CHECK(tm.segment_ms > 0);  // the caller's queue profiles: device stages are timed
    t.reset();
    // Released with the last tracker: the caller's counts are back.
    CHECK(cl.context_refs_settled(context_refs) == context_refs);
    CHECK(cl.queue_refs() == queue_refs);
  }
}

TEST_CASE("mrt_context_create_from_cl refuses bad handles, naming them", "[interop]") {
  CallerCl cl;
  mrt_context *c = reinterpret_cast<mrt_context *>(1);
  check_fails(mrt_context_create_from_cl(nullptr, cl.pocl.device, nullptr, &c), MRT_INVALID_VALUE, "context is NULL");
  CHECK(c == nullptr);
  check_fails(mrt_context_create_from_cl(cl.context, nullptr, nullptr, &c), MRT_INVALID_VALUE, "device is NULL");
  check_fails(mrt_context_create_from_cl(cl.context, cl.pocl.device, nullptr, nullptr), MRT_INVALID_VALUE,
              "out is NULL");
  // A queue of another context on the same device.
  CallerCl other;
  check_fails(mrt_context_create_from_cl(cl.context, cl.pocl.device, other.queue, &c), MRT_INVALID_VALUE,
              "queue belongs to another cl_context");
  // An out-of-order queue (where the driver makes one).
  cl_int err = CL_SUCCESS;
  cl_command_queue ooo =
      clCreateCommandQueue(cl.context, cl.pocl.device, CL_QUEUE_OUT_OF_ORDER_EXEC_MODE_ENABLE, &err);
  if (err == CL_SUCCESS) {
    check_fails(mrt_context_create_from_cl(cl.context, cl.pocl.device, ooo, &c), MRT_INVALID_VALUE,
                "queue is out of order");
    clReleaseCommandQueue(ooo);
  }
  CHECK(c == nullptr);
}

TEST_CASE("mrt_track_frame_cl: frames in a cl_mem give the host frames' poses", "[interop]") {
  const auto &frames = small16_frames();
  mrt_params p = small16_params();
  p.stride = p.width + 32;  // padded rows, at an offset into the buffer
  const size_t offset = 4096 + 64;
  const size_t extent = size_t(p.stride) * (p.height - 1) + p.width;
  mrt_params host_params = small16_params();
  Tracker reference = make_tracker(host_params);
  CallerCl cl;
  Context ctx = context_from(cl, true);
  Tracker t = tracker_on(ctx.get(), p);
  cl_int err = CL_SUCCESS;
  cl_mem buffer = clCreateBuffer(cl.context, CL_MEM_READ_WRITE, offset + extent, nullptr, &err);
  REQUIRE(err == CL_SUCCESS);
  std::vector<uint8_t> padded(extent, 0x5A);
  for (const auto &f : frames) {
    for (int y = 0; y < p.height; ++y)
      std::copy_n(f.pixels.begin() + size_t(y) * p.width, p.width, padded.begin() + size_t(y) * p.stride);
    // Not waited for: on the caller's queue the tracker's read comes after it.
    REQUIRE(clEnqueueWriteBuffer(cl.queue, buffer, CL_FALSE, offset, extent, padded.data(), 0, nullptr, nullptr) ==
            CL_SUCCESS);
    require_same_poses(track_cl(t.get(), buffer, offset), track(reference.get(), f.pixels));
  }
  // Bad buffers, offsets and sizes.
  std::vector<mrt_pose> poses(64);
  size_t n = 0;
  check_fails(mrt_track_frame_cl(t.get(), nullptr, 0, poses.data(), poses.size(), &n, nullptr), MRT_INVALID_VALUE,
              "buffer is NULL");
  check_fails(mrt_track_frame_cl(t.get(), buffer, offset + 1, poses.data(), poses.size(), &n, nullptr),
              MRT_INVALID_BUFFER_SIZE, "offset " + std::to_string(offset + 1));
  check_fails(mrt_track_frame_cl(t.get(), buffer, size_t(-1), poses.data(), poses.size(), &n, nullptr),
              MRT_INVALID_BUFFER_SIZE, "CL_MEM_SIZE " + std::to_string(offset + extent));
  CallerCl other;
  cl_mem foreign = clCreateBuffer(other.context, CL_MEM_READ_WRITE, offset + extent, nullptr, &err);
  REQUIRE(err == CL_SUCCESS);
  check_fails(mrt_track_frame_cl(t.get(), foreign, offset, poses.data(), poses.size(), &n, nullptr),
              MRT_INVALID_VALUE, "buffer belongs to another cl_context");
  check_fails(mrt_track_frame_cl(nullptr, buffer, offset, poses.data(), poses.size(), &n, nullptr),
              MRT_INVALID_VALUE, "tracker is NULL");
  clReleaseMemObject(foreign);
  clReleaseMemObject(buffer);
}

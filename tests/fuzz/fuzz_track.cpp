// libFuzzer target: mrt_track_frame through the public C API, OpenCL (PoCL)
// and all, with fuzzed geometry, Bayer pattern, parameters and contents.
// Input: 14 header bytes (see below), then the mosaic bytes, repeated to fill
// the frame (at most 256 x 256, so a run stays in the tens of milliseconds).
// Header bit 0x80 of byte 5 switches to raw, mostly invalid geometry and
// enum values, to reach the refusals. The contract checked: no crash, every
// status is MRT_SUCCESS or one this call documents, every failure leaves a
// one-line message in mrt_last_error(), *count <= max_robots, the poses
// filled are min(count, capacity), sorted by id then x, finite (heading NaN
// only by contract) and inside the frame, and the frame info agrees.
// The frame ends exactly at a PROT_NONE page: on PoCL the segment kernel
// reads the caller's frame in place (CL_MEM_USE_HOST_PTR), where ASan does
// not look, so a read past `size` by a kernel faults here instead.
// The context is made once (PoCL's kernel build takes seconds; later
// processes find it in MRT_PROGRAM_CACHE).
#include <sys/mman.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "mrt/mrt.h"

namespace {

mrt_context* g_ctx = nullptr;

[[noreturn]] void fail(const char* what, mrt_status s) {
  std::fprintf(stderr, "fuzz_track: %s (status %d %s; last error \"%s\")\n", what, static_cast<int>(s),
               mrt_status_string(s), mrt_last_error());
  std::abort();
}

// A failure must say why, in one line.
void check_message(const char* call, mrt_status s) {
  const char* m = mrt_last_error();
  if (!m || !*m || std::strchr(m, '\n')) fail(call, s);
  if (!mrt_status_string(s)) fail(call, s);
}

// `size` bytes that end where an unreadable page begins.
class GuardedBuffer {
 public:
  explicit GuardedBuffer(size_t size) {
    page_ = static_cast<size_t>(::sysconf(_SC_PAGESIZE));
    body_ = (size + page_ - 1) / page_ * page_;
    base_ = static_cast<uint8_t*>(
        ::mmap(nullptr, body_ + page_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0));
    if (base_ == MAP_FAILED) std::abort();
    if (::mprotect(base_ + body_, page_, PROT_NONE) != 0) std::abort();
    data_ = base_ + body_ - size;
  }
  ~GuardedBuffer() { ::munmap(base_, body_ + page_); }
  GuardedBuffer(const GuardedBuffer&) = delete;
  GuardedBuffer& operator=(const GuardedBuffer&) = delete;
  uint8_t* data() { return data_; }

 private:
  size_t page_ = 0, body_ = 0;
  uint8_t* base_ = nullptr;
  uint8_t* data_ = nullptr;
};

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // MRT_DEVICE picks another device; by default the PoCL CPU device.
  const char* spec = std::getenv("MRT_DEVICE");
  mrt_status s = mrt_context_create(spec && *spec ? spec : "pocl", &g_ctx);
  if (s != MRT_SUCCESS) fail("no OpenCL context", s);
  // PoCL compiles each kernel for its work-group size at its first enqueue
  // (seconds each, then kept in POCL_CACHE_DIR): track one small frame in
  // every kernel variant here, so the first fuzzed input does not hit
  // -timeout on the JIT.
  std::vector<uint8_t> frame(64 * 64, 128);
  for (int v = 0; v < 8; ++v) {
    mrt_params p;
    mrt_params_default(&p);
    p.width = p.height = 64;
    p.detector = (v & 1) ? MRT_DETECTOR_CHT : MRT_DETECTOR_CSW;
    p.downscale = (v >> 1) & 1;
    p.votes = (v & 4) ? 32 : 16;
    mrt_tracker* t = nullptr;
    size_t count = 0;
    if ((s = mrt_tracker_create(g_ctx, &p, &t)) != MRT_SUCCESS) fail("warm-up tracker", s);
    s = mrt_track_frame(t, frame.data(), frame.size(), nullptr, 0, &count, nullptr);
    if (s != MRT_SUCCESS) fail("warm-up frame", s);
    mrt_tracker_destroy(t);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // corpus_main.cpp calls no LLVMFuzzerInitialize.
  if (!g_ctx) LLVMFuzzerInitialize(nullptr, nullptr);
  constexpr size_t kHeader = 14;
  if (size < kHeader) return 0;
  const uint8_t* h = data;
  const bool raw = h[5] & 0x80;

  mrt_params p;
  mrt_params_default(&p);
  if (raw) {
    // Anything, mostly refused: zero, negative, odd, huge, stride < width.
    p.width = static_cast<int8_t>(h[0]) * 3;
    p.height = static_cast<int8_t>(h[1]) * 3;
    p.stride = static_cast<int8_t>(h[2]);
    p.bayer = static_cast<mrt_bayer>(static_cast<int8_t>(h[3]));
    p.num_colors = h[6] % 4;
    p.votes = h[7];
    p.detector = static_cast<mrt_detector>(h[12] % 4);
    if (h[0] == 0x7f) p.width = 1 << 20;
  } else {
    p.width = 2 * (1 + h[0] % 128);   // 2..256
    p.height = 2 * (1 + h[1] % 128);  // 2..256
    const int pad = h[2] % 40;
    p.stride = pad < 8 ? 0 : p.width + pad - 8;  // 0 (= width) or width..width+31
    p.bayer = static_cast<mrt_bayer>(h[3] & 3);
    p.num_colors = 1 + (h[5] & 1);
    p.votes = (h[5] & 8) ? 32 : 16;
    p.detector = (h[5] & 4) ? MRT_DETECTOR_CHT : MRT_DETECTOR_CSW;
    p.vote_threshold = h[7] % (p.votes + 1);
    p.decode_threads = h[12] % 3;
  }
  // 0: estimated from the frame; else 4..63 px (under 8 with downscale is refused).
  p.radius_px = h[4] == 0 ? 0.0f : 4.0f + static_cast<float>(h[4] % 60) + static_cast<float>(h[4] >> 6) * 0.25f;
  p.downscale = (h[5] >> 1) & 1;
  p.sobel_exact = (h[5] >> 4) & 1;
  p.unique_ids = (h[5] >> 5) & 1;
  p.white_balance = (h[5] >> 6) & 1;
  p.sobel_threshold = 1 + h[6] % 255;
  p.max_robots = 1 + h[8] % 64;
  p.white_balance_cols = 1 + (h[10] & 15);
  p.white_balance_rows = 1 + (h[10] >> 4);
  p.max_candidates = 1024 << (h[13] % 4);
  const size_t capacity = h[9] % 72;

  mrt_tracker* t = nullptr;
  mrt_status s = mrt_tracker_create(g_ctx, &p, &t);
  if (s != MRT_SUCCESS) {
    if (t) fail("tracker_create failed but set *out", s);
    if (s != MRT_INVALID_DIMENSIONS && s != MRT_INVALID_BAYER_PATTERN && s != MRT_INVALID_PARAMETER &&
        s != MRT_OUT_OF_HOST_MEMORY && s != MRT_OUT_OF_RESOURCES)
      fail("tracker_create: undocumented status", s);
    if (!raw && s == MRT_INVALID_DIMENSIONS) fail("tracker_create refused valid dimensions", s);
    check_message("tracker_create", s);
    return 0;
  }
  if (!t) fail("tracker_create succeeded without a tracker", s);

  const size_t stride = p.stride ? static_cast<size_t>(p.stride) : static_cast<size_t>(p.width);
  const size_t need = stride * static_cast<size_t>(p.height - 1) + static_cast<size_t>(p.width);
  // Byte 11: the whole stride x height, exactly what the API needs, or less.
  size_t frame_size = stride * static_cast<size_t>(p.height);
  if (h[11] & 0x80)
    frame_size = need > (h[11] & 0x7fu) + 1u ? need - ((h[11] & 0x7fu) + 1u) : 1;
  else if (h[11] & 0x40)
    frame_size = need;
  GuardedBuffer frame(frame_size);
  const uint8_t* px = data + kHeader;
  const size_t n = size - kHeader;
  for (size_t i = 0; i < frame_size; ++i) frame.data()[i] = n ? px[i % n] : 0;

  std::vector<mrt_pose> poses(capacity + 1);
  const size_t kSentinel = 0xdeadbeef;
  // Twice on one tracker when byte 3 says so: the second frame is tracked
  // with the radius the first one estimated.
  const int calls = (h[3] & 0x10) ? 2 : 1;
  for (int call = 0; call < calls; ++call) {
    size_t count = kSentinel;
    mrt_frame_info info;
    std::memset(&info, 0xa5, sizeof info);
    for (mrt_pose& q : poses) q.id = -77;
    s = mrt_track_frame(t, frame.data(), frame_size, capacity ? poses.data() : nullptr, capacity, &count, &info);
    if (frame_size < need) {
      if (s != MRT_INVALID_BUFFER_SIZE) fail("short frame not refused", s);
      check_message("track_frame", s);
      break;
    }
    if (s != MRT_SUCCESS && s != MRT_CAPACITY_TOO_SMALL) {
      if (s != MRT_OUT_OF_HOST_MEMORY && s != MRT_OUT_OF_RESOURCES) fail("track_frame: undocumented status", s);
      check_message("track_frame", s);
      break;
    }
    if (count == kSentinel) fail("count not set", s);
    if (count > static_cast<size_t>(p.max_robots)) fail("more poses than max_robots", s);
    if ((s == MRT_CAPACITY_TOO_SMALL) != (count > capacity)) fail("CAPACITY_TOO_SMALL iff count > capacity", s);
    if (s == MRT_CAPACITY_TOO_SMALL) check_message("track_frame", s);
    if (info.robots != count) fail("info.robots != count", s);
    if (info.unknown_ids > info.robots || info.unknown_headings > info.robots ||
        info.id_conflicts > info.unknown_ids || info.ids_by_elimination > info.robots)
      fail("frame info counts disagree", s);
    if (!std::isfinite(info.radius_px) || info.radius_px < 0 || !std::isfinite(info.radius_median_px))
      fail("frame info radius not finite", s);
    const size_t filled = count < capacity ? count : capacity;
    if (poses[filled].id != -77) fail("a pose written past min(count, capacity)", s);
    const float pi = 3.14159274f;
    size_t nan_headings = 0, unknown = 0;
    for (size_t i = 0; i < filled; ++i) {
      const mrt_pose& q = poses[i];
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || q.x < -0.5f || q.y < -0.5f ||
          q.x > static_cast<float>(p.width) - 0.5f || q.y > static_cast<float>(p.height) - 0.5f)
        fail("pose centre outside the frame", s);
      if (std::isnan(q.heading))
        ++nan_headings;
      else if (!(q.heading >= -pi && q.heading <= pi))
        fail("heading outside (-pi, pi]", s);
      if (q.id == MRT_ID_UNKNOWN)
        ++unknown;
      else if (q.id < 0 || q.id > 127 || (q.id >= 64) != (q.color == MRT_COLOR_BLUE))
        fail("id outside its colour's range", s);
      if (q.color != MRT_COLOR_RED && !(q.color == MRT_COLOR_BLUE && p.num_colors == 2))
        fail("colour not configured", s);
      if (!(q.confidence >= 0.0f && q.confidence <= 1.0f)) fail("confidence outside 0..1", s);
      if (!std::isfinite(q.radius) || q.radius <= 0) fail("radius not positive", s);
      if (i > 0 && (poses[i - 1].id > q.id || (poses[i - 1].id == q.id && poses[i - 1].x > q.x)))
        fail("poses not sorted by id then x", s);
    }
    if (filled == count && (nan_headings != info.unknown_headings || unknown != info.unknown_ids))
      fail("frame info counts differ from the poses", s);

    size_t rejected = kSentinel;
    s = mrt_tracker_rejections(t, nullptr, 0, &rejected);
    if (rejected == kSentinel || (s != MRT_SUCCESS && s != MRT_CAPACITY_TOO_SMALL)) fail("rejections", s);
    std::vector<mrt_rejection> rej(rejected);
    size_t again = kSentinel;
    s = mrt_tracker_rejections(t, rej.data(), rej.size(), &again);
    if (s != MRT_SUCCESS || again != rejected) fail("rejections: second call", s);
    for (const mrt_rejection& r : rej)
      if (static_cast<int>(r.reason) < 0 || r.reason >= MRT_REJECT_REASONS || !std::isfinite(r.x) ||
          !std::isfinite(r.y) || !std::isfinite(r.radius))
        fail("rejection out of range", s);
    mrt_timings tm;
    s = mrt_tracker_timings(t, &tm);
    if (s != MRT_SUCCESS || !(tm.total_ms >= 0)) fail("timings", s);
  }
  mrt_tracker_destroy(t);
  return 0;
}

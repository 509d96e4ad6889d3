#include "fake_arena.hpp"

#include <ifaddrs.h>
#include <netinet/in.h>
#include <arpa/inet.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <set>

#include "render/marker_renderer.hpp"
#include "render/scene_layout.hpp"
#include "render/scene_truth.hpp"

namespace live_test {
namespace {
// The simulator whose frame this thread is sending (set in fill(), which
// aravis calls on the simulator's thread right before it sends the frame).
thread_local FakeArena::Slot* t_sending = nullptr;

// splitmix64: a deterministic packet-loss sequence per camera.
double next_uniform(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}
}  // namespace
}  // namespace live_test

// aravis' simulator decides each GVSP packet with
// `g_random_double () >= gvsp_lost_packet_ratio` (send) on its own thread.
// This definition in the test program takes the place of GLib's for the
// whole process, so the tests know which frames left the simulator torn:
// on a simulator thread it returns 0 (left out; the ratio is set above 0)
// or 1 (sent); elsewhere it is a plain uniform number as GLib's would be.
extern "C" double g_random_double(void) {
  using live_test::t_sending;
  if (!t_sending) {
    thread_local std::mt19937_64 g{std::random_device{}()};
    return std::uniform_real_distribution<double>(0, 1)(g);
  }
  std::lock_guard<std::mutex> l(t_sending->m);
  const bool lose = t_sending->loss > 0 && live_test::next_uniform(t_sending->rng) < t_sending->loss;
  if (lose && !t_sending->frames.empty()) t_sending->frames.back().torn = true;
  return lose ? 0.0 : 1.0;
}

namespace live_test {

ArenaScenes render_scenes(int tile, int robots, int scenes, double fps, uint64_t seed) {
  ArenaScenes s;
  s.tile = tile;
  s.scene_ns = 5e9 / fps;
  for (int i = 0; i < scenes; ++i) {
    mrt::render::LayoutSpec l;
    l.width = l.height = 2 * tile;
    l.robots = robots;
    l.seed = seed + static_cast<uint64_t>(i);
    mrt::render::SceneSpec scene = mrt::render::random_scene(l);
    s.frames.push_back(mrt::render::render_scene(scene));
    s.truths.push_back(mrt::render::truth_from_scene(scene));
  }
  return s;
}

std::string camera_address(int camera) { return "127.0.0." + std::to_string(2 + camera); }

FakeArena::FakeArena(const ArenaScenes& scenes) : scenes_(scenes) {
  for (int c = 0; c < kCameras; ++c) {
    slots_[c].arena = this;
    slots_[c].camera = c;
  }
}

FakeArena::~FakeArena() {
  for (int c = 0; c < kCameras; ++c) stop(c);
}

bool FakeArena::start(int camera) {
  std::lock_guard<std::mutex> l(m_);
  Slot& s = slots_[camera];
  if (s.gv) return true;
  const std::string serial = "MRT" + std::to_string(camera);
  s.gv = arv_gv_fake_camera_new(camera_address(camera).c_str(), serial.c_str());
  if (!s.gv || !arv_gv_fake_camera_is_running(s.gv)) {
    if (s.gv) g_object_unref(s.gv);
    s.gv = nullptr;
    return false;
  }
  {
    std::lock_guard<std::mutex> f(s.m);
    ++s.runs;
    s.loss = lost_ratio_;
    s.rng = 0x5eed0000ULL + static_cast<uint64_t>(camera);
  }
  // The simulator then drops exactly the packets g_random_double (above)
  // says 0 for, none while the ratio here is 0; set once, before it streams.
  g_object_set(s.gv, "gvsp-lost-ratio", 0.5, nullptr);
  arv_fake_camera_set_fill_pattern(arv_gv_fake_camera_get_fake_camera(s.gv), &FakeArena::fill, &s);
  arv_fake_camera_set_trigger_frequency(arv_gv_fake_camera_get_fake_camera(s.gv), 500);
  return true;
}

void FakeArena::stop(int camera) {
  ArvGvFakeCamera* gv;
  {
    std::lock_guard<std::mutex> l(m_);
    gv = slots_[camera].gv;
    slots_[camera].gv = nullptr;
  }
  if (gv) g_object_unref(gv);  // joins the simulator's thread
}

void FakeArena::set_lost_packet_ratio(double ratio) {
  std::lock_guard<std::mutex> l(m_);
  lost_ratio_ = ratio;
  for (Slot& s : slots_) {
    {
      std::lock_guard<std::mutex> f(s.m);
      s.loss = ratio;
    }
  }
}

ArvFakeCamera* FakeArena::fake(int camera) {
  std::lock_guard<std::mutex> l(m_);
  return slots_[camera].gv ? arv_gv_fake_camera_get_fake_camera(slots_[camera].gv) : nullptr;
}

std::vector<EmittedFrame> FakeArena::emitted(int camera) {
  Slot& s = slots_[camera];
  std::lock_guard<std::mutex> l(s.m);
  return s.frames;
}

void FakeArena::fill(ArvBuffer* buffer, void* data, guint32, guint32, ArvPixelFormat) {
  Slot& s = *static_cast<Slot*>(data);
  const ArenaScenes& sc = s.arena->scenes_;
  const size_t scene = sc.scene_at(arv_buffer_get_timestamp(buffer));
  const auto& frame = sc.frames[scene];
  {
    // The simulator sends this frame's packets next, on this thread.
    std::lock_guard<std::mutex> l(s.m);
    s.frames.push_back({arv_buffer_get_frame_id(buffer), scene, false, s.runs - 1,
                        arv_buffer_get_timestamp(buffer)});
  }
  t_sending = &s;
  const int w = std::min(arv_buffer_get_image_width(buffer), sc.tile);
  const int h = std::min(arv_buffer_get_image_height(buffer), sc.tile);
  // The fake allocated the buffer for its payload, width x height bytes in
  // an 8-bit format; arv_buffer_get_data's size is not set yet here.
  auto* out = static_cast<uint8_t*>(const_cast<void*>(arv_buffer_get_data(buffer, nullptr)));
  const int x0 = (s.camera % 2) * sc.tile, y0 = (s.camera / 2) * sc.tile;
  for (int y = 0; y < h; ++y)
    std::memcpy(out + static_cast<size_t>(y) * w,
                frame.mosaic.data() + static_cast<size_t>(y0 + y) * frame.width + x0, w);
}

namespace {

std::set<std::string> local_ipv4() {
  std::set<std::string> out;
  ifaddrs* list = nullptr;
  if (::getifaddrs(&list) != 0) return out;
  for (ifaddrs* a = list; a; a = a->ifa_next) {
    if (!a->ifa_addr || a->ifa_addr->sa_family != AF_INET) continue;
    char b[INET_ADDRSTRLEN];
    ::inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(a->ifa_addr)->sin_addr, b, sizeof b);
    out.insert(b);
  }
  ::freeifaddrs(list);
  return out;
}

}  // namespace

void ensure_camera_addresses(int argc, char** argv) {
  const auto have = local_ipv4();
  bool all = true;
  for (int c = 0; c < kCameras; ++c) all = all && have.count(camera_address(c));
  if (all) return;
  if (std::getenv("MRT_LIVE_TEST_NETNS")) {
    std::fprintf(stderr,
                 "test_live: inside the new namespace, 127.0.0.2..5 are still missing "
                 "(ip addr add failed?)\n");
    std::exit(1);
  }
  std::string script = "ip link set lo up";
  for (int c = 0; c < kCameras; ++c) script += " && ip addr add " + camera_address(c) + "/8 dev lo";
  script += " && exec \"$0\" \"$@\"";
  std::vector<char*> args = {const_cast<char*>("unshare"), const_cast<char*>("-rn"),
                             const_cast<char*>("sh"), const_cast<char*>("-c"),
                             const_cast<char*>(script.c_str())};
  for (int i = 0; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  ::setenv("MRT_LIVE_TEST_NETNS", "1", 1);
  ::execvp("unshare", args.data());
  std::fprintf(stderr,
               "test_live: 127.0.0.2..5 are not on any interface and 'unshare -rn' could not "
               "run (%s); add them (ip addr add 127.0.0.2/8 dev lo ...) or allow user "
               "namespaces\n",
               std::strerror(errno));
  std::exit(1);
}

}  // namespace live_test

// Four aravis GigE Vision fake cameras (the real GVCP/GVSP protocols over
// UDP) on 127.0.0.2..5, each streaming its quadrant of rendered arena
// frames. The scene shown changes every few frame periods, chosen from the
// frame's own timestamp, so a test knows from the timestamps mrt-live
// reports which ground truth each arena frame must match. The simulators
// run free, each with its own phase (a few ms apart), so an arena frame
// taken right at a scene change may hold both scenes: tests skip those.
#pragma once

#include <arv.h>

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "render/scene_spec.hpp"
#include "truth_json.hpp"

namespace live_test {

constexpr int kCameras = 4;

struct ArenaScenes {
  int tile = 0;  // tile side; the arena is 2 tile x 2 tile
  double scene_ns = 0;  // how long each scene is shown
  std::vector<mrt::render::RenderedFrame> frames;
  std::vector<mrt::tools::Truth> truths;
  // The scene a camera shows at this timestamp (the same for every camera).
  size_t scene_at(uint64_t timestamp_ns) const {
    return static_cast<size_t>(static_cast<double>(timestamp_ns) / scene_ns) % frames.size();
  }
};

// `scenes` arenas of 2 tile x 2 tile with `robots` robots each, some on the
// seams, each shown for five frame periods at `fps`.
ArenaScenes render_scenes(int tile, int robots, int scenes, double fps, uint64_t seed);

std::string camera_address(int camera);  // "127.0.0.2" ...

// One frame a simulator sent: its frame ID (the simulator's own count; GVSP
// carries its low 16 bits), the scene it showed, and whether the simulator
// left out one of its packets (the injected loss).
struct EmittedFrame {
  uint64_t frame_id = 0;
  size_t scene = 0;
  bool torn = false;
  int run = 0;  // which start() of the simulator sent it: 0, then 1 after a restart, ...
  uint64_t timestamp_ns = 0;  // the frame's timestamp (the simulator's real-time clock)
};

class FakeArena {
 public:
  explicit FakeArena(const ArenaScenes& scenes);
  ~FakeArena();
  FakeArena(const FakeArena&) = delete;
  FakeArena& operator=(const FakeArena&) = delete;

  // Starts camera c's simulator; false if it could not bind its address.
  // A software trigger is taken within 2 ms (the simulator looks for one
  // 500 times a second; aravis' default is 25, slower than the triggers).
  bool start(int camera);
  // Destroys it: its sockets close, as if the camera lost power.
  void stop(int camera);
  // The simulator's share of GVSP packets that it does not send. Which
  // packets it leaves out is decided here (the simulator asks
  // g_random_double, which this library provides for the simulator
  // threads), so every frame it sends is known whole or torn.
  void set_lost_packet_ratio(double ratio);
  // Every frame camera c's simulators sent, over all their runs.
  std::vector<EmittedFrame> emitted(int camera);
  // The simulator of camera c (nullptr while stopped), to read its registers.
  ArvFakeCamera* fake(int camera);

  struct Slot {
    FakeArena* arena = nullptr;
    int camera = 0;
    ArvGvFakeCamera* gv = nullptr;
    std::mutex m;  // the fields below: the simulator's thread writes them
    double loss = 0;
    uint64_t rng = 0;
    std::vector<EmittedFrame> frames;
    int runs = 0;  // start() calls so far
  };

 private:
  static void fill(ArvBuffer* buffer, void* data, guint32, guint32, ArvPixelFormat);

  const ArenaScenes& scenes_;
  std::mutex m_;
  std::array<Slot, kCameras> slots_;
  double lost_ratio_ = 0;
};

// Adds 127.0.0.2..5 where they are missing by re-executing this program in
// its own user and network namespace (`unshare -rn`) with those addresses
// on its loopback. Returns only when they exist; exits with a message when
// they cannot be made.
void ensure_camera_addresses(int argc, char** argv);

}  // namespace live_test

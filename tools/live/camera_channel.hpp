// One camera's acquisition thread: pops frames from its aravis stream into a
// small ring of tiles the tracker can pin, counts what arrived and what was
// lost, notices a camera that went silent and reopens it when it answers.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "camera_setup.hpp"
#include "frame_matcher.hpp"

namespace mrt::live {

struct TileFrame {
  std::vector<uint8_t> pixels;  // width x height, stride == width
  uint64_t frame_id = 0;
  uint64_t camera_ns = 0;       // the camera's timestamp
  uint64_t host_ns = 0;         // aravis' host timestamp at arrival (CLOCK_REALTIME)
  int64_t arrival_steady_ns = 0;
};

struct ChannelCounters {
  uint64_t completed = 0;
  // Frames the camera sent that did not arrive complete: the frame IDs
  // missing between two complete frames (whether aravis handed us an
  // incomplete buffer for them or nothing at all), plus the incomplete
  // buffers before the first and after the last complete frame of an open
  // (dropped_outside). An incomplete buffer's own frame ID is not used: aravis
  // sets it from the leader packet, so when the leader is the packet lost the
  // buffer still holds the ID of the frame it carried before.
  uint64_t dropped = 0;
  uint64_t dropped_outside = 0;  // of dropped: incomplete buffers outside first_id..last_id
  bool have_ids = false;         // first_id..last_id: the complete frames since the camera
  uint64_t first_id = 0, last_id = 0;  // was last (re)opened, or since its frame IDs restarted
  uint64_t missing_packets = 0;  // over all opens of the camera
  uint64_t resent_packets = 0;
  uint64_t lost = 0;             // times the camera was reported lost
  uint64_t reopened = 0;
  bool online = false;
};

// Wakes the tracker whenever any camera has a new frame.
struct FrameSignal {
  std::mutex m;
  std::condition_variable cv;
  uint64_t generation = 0;
  void notify() {
    { std::lock_guard<std::mutex> l(m); ++generation; }
    cv.notify_one();
  }
};

class CameraChannel {
 public:
  using Report = std::function<void(const std::string&)>;
  CameraChannel(int index, std::string id, CameraSettings settings, double lost_after_s,
                FrameSignal& signal, Report report);
  ~CameraChannel();
  CameraChannel(const CameraChannel&) = delete;
  CameraChannel& operator=(const CameraChannel&) = delete;

  // Opens the camera on the calling thread (a camera missing at start is an
  // error, not something to wait for) and starts the acquisition thread.
  bool start(std::string& error);
  void stop();

  int width() const { return width_; }
  int height() const { return height_; }
  double frequency() const { return frequency_; }
  const std::string& id() const { return id_; }
  const std::string& description() const { return description_; }

  // Frames ready to be matched. Empty while the camera is lost.
  std::vector<Candidate> candidates(bool camera_clock) const;
  // A pinned slot is not overwritten until unpin(); at most one at a time.
  // nullptr when the slot no longer holds the candidate's frame.
  const TileFrame* pin(const Candidate& c);
  void unpin(int slot);
  ChannelCounters counters() const;

 private:
  static constexpr int kSlots = 4;
  void run();
  void receive(ArvBuffer* buffer);
  bool reopen();
  void go_lost(double silent_s);
  void fold_packet_counts();

  const int index_;
  const std::string id_;
  const CameraSettings settings_;
  const double lost_after_s_;
  FrameSignal& signal_;
  Report report_;
  OpenCamera cam_;
  int width_ = 0, height_ = 0;
  double frequency_ = 0;
  std::string description_;
  std::thread thread_;
  std::atomic<bool> stop_{false};

  mutable std::mutex m_;
  TileFrame slots_[kSlots];
  bool valid_[kSlots] = {};
  int pinned_ = -1;
  uint64_t seq_[kSlots] = {};
  uint64_t next_seq_ = 1;
  ChannelCounters counters_;
  uint64_t base_missing_ = 0, base_resent_ = 0;  // packet counts of earlier opens
  uint64_t pending_incomplete_ = 0;  // incomplete buffers since the last complete frame
};

}  // namespace mrt::live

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

// A run of frame IDs: from the first complete frame of an open (or after
// the IDs restarted) to the last complete frame before it ended.
struct IdSpan {
  uint64_t first = 0, last = 0;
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
  // Every span of this session, the current one last (counters() adds it):
  // a reopen or lost camera ends one, so completed + dropped - dropped_outside
  // = the frames in all of them, across reopens.
  std::vector<IdSpan> spans;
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
  // The camera's frame period as it is: the lower quartile of the last
  // intervals between consecutive complete frames on that clock; 0 until
  // kMinIntervals are measured. A lost frame whose loss the IDs do not
  // show (a buffer handed over with the ID it held before) makes one
  // interval twice the period, never one shorter: with the median of the
  // first two or three, one such interval doubled the period, and the
  // matcher's tolerance (0.6 of it) let an arena frame join tiles a whole
  // period apart (seen with 2 % of packets lost).
  double measured_period_s(bool camera_clock) const;
  // The sequence number the newest complete frame got (0: none yet).
  uint64_t latest_seq() const;
  // One software trigger; false (with the reason) while the camera is lost
  // or when it refused. Safe from any thread: the camera is not closed or
  // reopened meanwhile.
  bool software_trigger(std::string& error);
  bool ptp() const { return ptp_; }
  // Silence counts towards --lost-after from this steady-clock time on. A
  // software-triggered camera sends nothing until the triggers start, so
  // its silence counts only from then (run_live says when).
  void watch_silence_from(int64_t steady_ns) { silence_floor_ns_ = steady_ns; }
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
  // A lost camera's objects, kept until it answers again: releasing them
  // while it is silent costs aravis' GVCP retries (about 7.5 s in 0.8.26:
  // the stream's and the control channel's writes), which would stall the
  // reopen attempts and the exit.
  OpenCamera dead_;
  int width_ = 0, height_ = 0;
  double frequency_ = 0;
  bool ptp_ = false;
  std::string address_;  // where the camera answered at start (IPv4), for quick probes
  std::string description_;
  std::mutex camera_m_;  // cam_.camera against close/reopen while a trigger is sent
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<int64_t> silence_floor_ns_{0};

  mutable std::mutex m_;
  TileFrame slots_[kSlots];
  bool valid_[kSlots] = {};
  int pinned_ = -1;
  uint64_t seq_[kSlots] = {};
  uint64_t next_seq_ = 1;
  ChannelCounters counters_;
  uint64_t base_missing_ = 0, base_resent_ = 0;  // packet counts of earlier opens
  uint64_t pending_incomplete_ = 0;  // incomplete buffers since the last complete frame
  static constexpr size_t kIntervals = 15;
  static constexpr size_t kMinIntervals = 4;
  struct Intervals {
    uint64_t last_ns = 0;            // the previous complete frame's timestamp
    std::vector<uint64_t> recent;    // ring of the last kIntervals
    size_t next = 0;
    void add(uint64_t ns, bool consecutive);
    double period_s() const;  // see measured_period_s
  };
  Intervals host_intervals_, camera_intervals_;
  void end_span();  // with m_ held
};

}  // namespace mrt::live

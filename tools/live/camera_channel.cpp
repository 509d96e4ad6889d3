#include "camera_channel.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>

namespace mrt::live {
namespace {

int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// GigE Vision 1.x frame IDs are 16 bit and skip 0 when they wrap; a jump of
// more than this is a restarted camera, not lost frames.
constexpr uint64_t kMaxGap = 1000;

// Whether frame `id` continues the run of frame IDs that `last` ended, and
// if so how many IDs lie between them (frames the camera sent that did not
// arrive complete). False: the IDs restarted or jumped, a new run begins.
bool continues_run(uint64_t last, uint64_t id, uint64_t& gap) {
  if (id > last && id - last - 1 <= kMaxGap) {
    gap = id - last - 1;
    return true;
  }
  if (id >= 1 && id <= 65535 && last <= 65535 && last > 65535 - kMaxGap && id < last &&
      (65535 - last) + (id - 1) <= kMaxGap) {
    gap = (65535 - last) + (id - 1);
    return true;
  }
  return false;
}

}  // namespace

void CameraChannel::Intervals::add(uint64_t ns, bool consecutive) {
  if (consecutive && last_ns > 0 && ns > last_ns) {
    if (recent.size() < kIntervals)
      recent.push_back(ns - last_ns);
    else
      recent[next] = ns - last_ns;
    next = (next + 1) % kIntervals;
  }
  last_ns = ns;
}

double CameraChannel::Intervals::period_s() const { return period_from_intervals(recent, kMinIntervals); }

CameraChannel::CameraChannel(int index, std::string id, CameraSettings settings,
                             double lost_after_s, FrameSignal& signal, Report report)
    : index_(index),
      id_(std::move(id)),
      settings_(std::move(settings)),
      lost_after_s_(lost_after_s),
      signal_(signal),
      report_(std::move(report)) {
  if (settings_.trigger == CameraSettings::Trigger::kSoftware) silence_floor_ns_ = INT64_MAX;
}

CameraChannel::~CameraChannel() { stop(); }

bool CameraChannel::start(std::string& error) {
  if (!open_camera(id_, settings_, cam_, error)) return false;
  width_ = cam_.width;
  height_ = cam_.height;
  frequency_ = cam_.frequency;
  ptp_ = cam_.ptp;
  address_ = cam_.address;
  description_ = cam_.description;
  for (auto& s : slots_) s.pixels.assign(static_cast<size_t>(width_) * height_, 0);
  {
    std::lock_guard<std::mutex> l(m_);
    counters_.online = true;
  }
  thread_ = std::thread([this] { run(); });
  return true;
}

void CameraChannel::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  // A camera still lost at the end is released only if it answers again;
  // otherwise its objects are left to the process's exit (their release
  // could only time out, for seconds).
  if (dead_.camera && camera_answers(dead_.address)) close_camera(dead_);
  // Only once: the packet counts live in the stream that close_camera frees.
  if (!cam_.camera) return;
  fold_packet_counts();
  std::lock_guard<std::mutex> l(camera_m_);
  close_camera(cam_);
}

bool CameraChannel::software_trigger(std::string& error) {
  std::lock_guard<std::mutex> l(camera_m_);
  return fire_software_trigger(cam_, error);
}

void CameraChannel::end_span() {
  if (counters_.have_ids) counters_.spans.push_back({counters_.first_id, counters_.last_id});
  counters_.have_ids = false;
}

void CameraChannel::fold_packet_counts() {
  uint64_t missing, resent;
  stream_packet_counts(cam_.stream, missing, resent);
  std::lock_guard<std::mutex> l(m_);
  counters_.missing_packets = base_missing_ + missing;
  counters_.resent_packets = base_resent_ + resent;
}

void CameraChannel::run() {
  int64_t last_frame = steady_ns();
  int64_t last_counts = last_frame;
  while (!stop_) {
    if (!cam_.stream) {
      // Lost: try again about once a second until it answers or we stop.
      if (reopen()) {
        last_frame = steady_ns();
        continue;
      }
      for (int i = 0; i < 10 && !stop_; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
      continue;
    }
    ArvBuffer* buffer = arv_stream_timeout_pop_buffer(cam_.stream, 100000);
    const int64_t now = steady_ns();
    if (buffer) {
      if (arv_buffer_get_status(buffer) == ARV_BUFFER_STATUS_SUCCESS) last_frame = now;
      receive(buffer);
      arv_stream_push_buffer(cam_.stream, buffer);
    }
    if (now - last_counts > 250000000) {
      fold_packet_counts();
      last_counts = now;
    }
    const int64_t silent_from = std::max(last_frame, silence_floor_ns_.load());
    if (now - silent_from > static_cast<int64_t>(lost_after_s_ * 1e9))
      go_lost(static_cast<double>(now - silent_from) * 1e-9);
  }
}

void CameraChannel::receive(ArvBuffer* buffer) {
  // A buffer still CLEARED held no frame: aravis hands an input buffer back
  // unfilled when a packet it cannot start a frame with arrives (a stray or
  // test packet, as the packet size check on a reopened camera sends). Seen
  // as four phantom drops (frame ID 0, no payload) on a reopened camera.
  if (arv_buffer_get_status(buffer) == ARV_BUFFER_STATUS_CLEARED) return;
  const uint64_t id = arv_buffer_get_frame_id(buffer);
  size_t size = 0;
  const void* data = arv_buffer_get_data(buffer, &size);
  // A payload shorter than its image (one byte a pixel) would leave the
  // slot's tail as it was: it counts as incomplete.
  const bool ok = arv_buffer_get_status(buffer) == ARV_BUFFER_STATUS_SUCCESS &&
                  arv_buffer_get_payload_type(buffer) == ARV_BUFFER_PAYLOAD_TYPE_IMAGE &&
                  arv_buffer_get_image_width(buffer) == width_ &&
                  arv_buffer_get_image_height(buffer) == height_ && data &&
                  size >= static_cast<size_t>(width_) * height_;
  int slot = -1;
  {
    std::lock_guard<std::mutex> l(m_);
    if (!ok) {
      // An incomplete frame is never tracked: a missing packet would be a
      // stripe of stale pixels, and stale pixels make wrong poses. It is a
      // drop now; which frame it was is known only from the gap in the
      // complete frames' IDs, which then replaces this count.
      ++counters_.dropped;
      ++pending_incomplete_;
      return;
    }
    uint64_t gap = 0;
    if (counters_.have_ids && continues_run(counters_.last_id, id, gap)) {
      // The incomplete buffers since the last complete frame were some of
      // the `gap` missing IDs; the gap is the exact count.
      if (gap >= pending_incomplete_) {
        counters_.dropped += gap - pending_incomplete_;
      } else {  // more buffers than IDs (not seen from aravis): keep them as drops
        counters_.dropped_outside += pending_incomplete_ - gap;
      }
    } else {
      // The first complete frame of this open, or the IDs restarted: what
      // was pending lies outside any run of known IDs.
      end_span();
      counters_.dropped_outside += pending_incomplete_;
      counters_.have_ids = true;
      counters_.first_id = id;
    }
    const bool consecutive = counters_.have_ids && counters_.last_id != id && gap == 0 &&
                             counters_.first_id != id;
    pending_incomplete_ = 0;
    counters_.last_id = id;
    ++counters_.completed;
    host_intervals_.add(arv_buffer_get_system_timestamp(buffer), consecutive);
    camera_intervals_.add(arv_buffer_get_timestamp(buffer), consecutive);
    // Overwrite the oldest slot the tracker has not pinned.
    uint64_t oldest = UINT64_MAX;
    for (int s = 0; s < kSlots; ++s) {
      if (s == pinned_) continue;
      const uint64_t q = valid_[s] ? seq_[s] : 0;
      if (q < oldest) {
        oldest = q;
        slot = s;
      }
    }
    valid_[slot] = false;
  }
  TileFrame& t = slots_[slot];
  // Copied out so the aravis buffer goes straight back to the stream: the
  // tracker may hold a tile longer than the camera's frame period.
  std::memcpy(t.pixels.data(), data, t.pixels.size());
  t.frame_id = id;
  t.camera_ns = arv_buffer_get_timestamp(buffer);
  t.host_ns = arv_buffer_get_system_timestamp(buffer);
  t.arrival_steady_ns = steady_ns();
  {
    std::lock_guard<std::mutex> l(m_);
    valid_[slot] = true;
    seq_[slot] = next_seq_++;
  }
  signal_.notify();
}

void CameraChannel::go_lost(double silent_s) {
  fold_packet_counts();
  {
    std::lock_guard<std::mutex> l(m_);
    base_missing_ = counters_.missing_packets;
    base_resent_ = counters_.resent_packets;
    ++counters_.lost;
    counters_.online = false;
    for (bool& v : valid_) v = false;
    // Incomplete frames after the last complete one stay drops; the next
    // open starts a new span of frame IDs.
    counters_.dropped_outside += pending_incomplete_;
    pending_incomplete_ = 0;
    end_span();  // still reported while the camera stays lost
    host_intervals_.last_ns = camera_intervals_.last_ns = 0;
  }
  char b[64];
  std::snprintf(b, sizeof b, "%.1f", silent_s);
  report_("camera " + std::to_string(index_) + " (" + id_ + "): no frame for " + b +
          " s, lost; its tile is black until it is back" +
          (settings_.trigger == CameraSettings::Trigger::kHardware
               ? " (or its trigger line had no pulse)" : ""));
  {
    std::lock_guard<std::mutex> l(camera_m_);
    dead_ = cam_;
    cam_ = OpenCamera{};
  }
  signal_.notify();
}

bool CameraChannel::reopen() {
  // A camera that does not answer GVCP is not back: asked in 0.3 s rather
  // than in aravis' seconds of opening attempts.
  // Only where the user named the address: a serial number's address may
  // have changed while the camera was away (aravis finds it again).
  if (address_ == id_ && !camera_answers(address_)) return false;
  close_camera(dead_);  // it answers: released at once
  std::string error;
  OpenCamera c;
  if (!open_camera(id_, settings_, c, error)) return false;
  if (c.width != width_ || c.height != height_) {
    report_("camera " + std::to_string(index_) + " (" + id_ + "): back with " +
            std::to_string(c.width) + "x" + std::to_string(c.height) + " frames instead of " +
            std::to_string(width_) + "x" + std::to_string(height_) + "; left closed");
    close_camera(c);
    return false;
  }
  {
    std::lock_guard<std::mutex> l(camera_m_);
    cam_ = c;
  }
  {
    std::lock_guard<std::mutex> l(m_);
    ++counters_.reopened;
    counters_.online = true;
  }
  report_("camera " + std::to_string(index_) + " (" + id_ + "): back, reopened");
  return true;
}

std::vector<Candidate> CameraChannel::candidates(bool camera_clock) const {
  std::lock_guard<std::mutex> l(m_);
  std::vector<Candidate> out;
  if (!counters_.online) return out;
  for (int s = 0; s < kSlots; ++s)
    if (valid_[s])
      out.push_back({s, camera_clock ? slots_[s].camera_ns : slots_[s].host_ns,
                     slots_[s].arrival_steady_ns, seq_[s]});
  return out;
}

const TileFrame* CameraChannel::pin(const Candidate& c) {
  std::lock_guard<std::mutex> l(m_);
  if (!valid_[c.slot] || seq_[c.slot] != c.seq) return nullptr;
  pinned_ = c.slot;
  return &slots_[c.slot];
}

void CameraChannel::unpin(int slot) {
  std::lock_guard<std::mutex> l(m_);
  if (pinned_ == slot) pinned_ = -1;
}

double CameraChannel::measured_period_s(bool camera_clock) const {
  std::lock_guard<std::mutex> l(m_);
  return (camera_clock ? camera_intervals_ : host_intervals_).period_s();
}

uint64_t CameraChannel::latest_seq() const {
  std::lock_guard<std::mutex> l(m_);
  return next_seq_ - 1;
}

ChannelCounters CameraChannel::counters() const {
  std::lock_guard<std::mutex> l(m_);
  ChannelCounters c = counters_;
  if (c.have_ids) c.spans.push_back({c.first_id, c.last_id});
  // Incomplete buffers since the last complete frame lie after last_id.
  c.dropped_outside += pending_incomplete_;
  return c;
}

}  // namespace mrt::live

#include "live_run.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "arena_tracker.hpp"
#include "camera_channel.hpp"
#include "core_keep_awake.hpp"
#include "frame_matcher.hpp"
#include "live_record.hpp"
#include "live_status.hpp"
#include "software_trigger.hpp"
#include "pose_writer.hpp"
#include "field_filter.hpp"
#include "rig_api.hpp"
#include "rig_file.hpp"
#include "track_stage.hpp"
#if MRT_LIVE_PUBLISH
#include "detection_sender.hpp"
#include "ssl_publisher.hpp"
#include "tracked_packet.hpp"
#endif

namespace mrt::live {
namespace {

using Clock = std::chrono::steady_clock;

int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
      .count();
}

// stderr is shared by the camera threads' reports and the status line.
std::mutex g_err_mutex;
void say(const std::string& text) {
  std::lock_guard<std::mutex> l(g_err_mutex);
  std::fprintf(stderr, "%s\n", text.c_str());
  std::fflush(stderr);
}

int fail(const std::string& e) {
  say("mrt-live: error: " + e);
  return 1;
}

std::string frame_name(uint64_t index) {
  char b[32];
  std::snprintf(b, sizeof b, "%06llu.pgm", static_cast<unsigned long long>(index));
  return b;
}

// Per camera: {"camera": 0, "frame_id": 12, "timestamp_ns": ..., "host_ns": ...}
// or null when its tile was black.
nlohmann::json camera_meta(const std::vector<const TileFrame*>& used) {
  nlohmann::json cams = nlohmann::json::array();
  for (size_t c = 0; c < used.size(); ++c) {
    if (!used[c]) {
      cams.push_back(nullptr);
      continue;
    }
    cams.push_back({{"camera", c},
                    {"frame_id", used[c]->frame_id},
                    {"timestamp_ns", used[c]->camera_ns},
                    {"host_ns", used[c]->host_ns}});
  }
  return cams;
}

using Cameras = std::vector<std::unique_ptr<CameraChannel>>;

// Set-up: every camera streaming, all with one region size.
bool start_cameras(const LiveOptions& o, Cameras& cams, std::string& error) {
  for (size_t c = 0; c < cams.size(); ++c) {
    if (!cams[c]->start(error)) return false;
    say("mrt-live: camera " + std::to_string(c) + ": " + cams[c]->description() + " (" + o.cameras[c] + "), " +
        std::to_string(cams[c]->width()) + "x" + std::to_string(cams[c]->height()) + " " + o.camera.pixel_format);
    if (cams[c]->width() != cams[0]->width() || cams[c]->height() != cams[0]->height()) {
      error = "camera " + std::to_string(c) + " gives " + std::to_string(cams[c]->width()) + "x" +
              std::to_string(cams[c]->height()) + " frames, camera 0 " + std::to_string(cams[0]->width()) + "x" +
              std::to_string(cams[0]->height()) + "; every camera needs the same region (--width, --height)";
      return false;
    }
  }
  return true;
}

// Set-up, --calibration: the cameras are the rig's, in its order, each its
// own view at the size it was calibrated at.
bool read_rig(const LiveOptions& o, const Cameras& cams, mrt::tools::RigCalibration& rig_file,
              mrt::tools::RigForApi& rig, std::string& error) {
  if (!mrt::tools::read_rig_file(o.calibration, rig_file, error)) return false;
  if (rig_file.cameras.size() != cams.size()) {
    error = o.calibration + " has " + std::to_string(rig_file.cameras.size()) + " cameras but " +
            std::to_string(cams.size()) + " were given (one per rig camera, in its order)";
    return false;
  }
  for (size_t c = 0; c < cams.size(); ++c) {
    const auto& rc = rig_file.cameras[c];
    if (rc.image_width != cams[c]->width() || rc.image_height != cams[c]->height()) {
      error = "camera " + std::to_string(c) + " gives " + std::to_string(cams[c]->width()) + "x" +
              std::to_string(cams[c]->height()) + " frames but " + o.calibration + " calibrated it at " +
              std::to_string(rc.image_width) + "x" + std::to_string(rc.image_height);
      return false;
    }
  }
  mrt::tools::rig_for_api(rig_file, rig);
  return true;
}

// Set-up: the tracker for tw x th tiles, its kernels built on a black frame.
bool open_tracker(const LiveOptions& o, int tw, int th, const mrt::tools::RigForApi* rig, ArenaTracker& tracker,
                  std::string& error) {
  if (!tracker.open(o.tracker.device, o.tracker.params, o.columns, o.rows, tw, th, rig ? &rig->rig : nullptr, error))
    return false;
  say(std::string("mrt-live: tracking ") + std::to_string(tracker.arena_width()) + "x" +
      std::to_string(tracker.arena_height()) + " arena frames on " + tracker.device_name());
  // OpenCL runtimes (PoCL) may compile kernels at their first launch: a
  // black frame takes that hit now, not the first camera frames.
  const std::vector<uint8_t> zeros(static_cast<size_t>(tw) * th, 0);
  std::vector<const uint8_t*> tiles(o.cameras.size(), zeros.data());
  std::vector<mrt_pose> none;
  mrt_frame_info info{};
  mrt_timings timings{};
  return tracker.track(tiles, none, info, timings, error);
}

// Set-up: the pose lines' file (--output), or stdout.
bool open_output(const LiveOptions& o, FILE*& out, std::string& error) {
  out = stdout;
  if (o.output.empty()) return true;
  out = std::fopen(o.output.c_str(), "wb");
  if (out) return true;
  error = o.output + ": cannot write: " + std::strerror(errno);
  return false;
}

#if MRT_LIVE_PUBLISH
// --publish and --publish-tracked: each arena frame's robots and tracks as
// SSL packets, a send failure reported once per kind, not once per frame.
struct LivePublishers {
  std::unique_ptr<mrt::publish::SslPublisher> publisher;
  std::unique_ptr<mrt::publish::DetectionSender> sender;  // after publisher: it holds a reference
  mrt::publish::FieldMapping mapping;
  // --publish-tracked: the tracks as TrackerWrapperPackets, one UUID per run.
  std::unique_ptr<mrt::publish::SslPublisher> tracked_publisher;
  const std::string tracked_uuid = mrt::publish::random_uuid();
  std::string last_error;

  bool open(const LiveOptions& o, const ArenaTracker& tracker, const mrt::tools::RigCalibration& rig_file,
            std::string& error) {
    mapping = o.publish.mapping;
    if (!o.publish.origin_given) {
      mapping.origin_x = tracker.arena_width() / 2.0;
      mapping.origin_y = tracker.arena_height() / 2.0;
    }
    if (o.publish.target) {
      publisher = std::make_unique<mrt::publish::SslPublisher>();
      if (!publisher->open(*o.publish.target, error)) return false;
      sender = std::make_unique<mrt::publish::DetectionSender>(*publisher, tracker.calibrated() ? &rig_file : nullptr);
    }
    if (o.publish.tracked_target) {
      tracked_publisher = std::make_unique<mrt::publish::SslPublisher>();
      if (!tracked_publisher->open(*o.publish.tracked_target, error)) return false;
    }
    return true;
  }

  // The frame's robots stamped with its newest tile's capture times (host
  // clock for t_capture, which clients compare with t_sent), its tracks
  // with the host capture time the filter used.
  void send(const mrt::replay::FrameResult& result, unsigned camera_id, uint64_t capture_host_ns,
            uint64_t capture_camera_ns) {
    std::string error;
    if (publisher) {
      mrt::publish::DetectionFrame df;
      df.frame_number = static_cast<uint32_t>(result.frame);
      df.camera_id = camera_id;
      df.robots = result.poses;
      df.t_capture = static_cast<double>(capture_host_ns) * 1e-9;
      df.t_capture_camera = static_cast<double>(capture_camera_ns) * 1e-9;
      if (!sender->send(df, mapping, error)) report_once(error);
    }
    if (tracked_publisher) {
      mrt::publish::TrackedFrameOut tf;
      tf.frame_number = static_cast<uint32_t>(result.frame);
      tf.timestamp = static_cast<double>(capture_host_ns) * 1e-9;
      tf.tracks = result.tracks;
      // Tracks of a calibrated rig are field mm already.
      const mrt::publish::FieldMapping track_map =
          result.tracks_in_field ? mrt::publish::FieldMapping::field_units() : mapping;
      if (!tracked_publisher->send_bytes(mrt::publish::encode_tracker_packet(tf, track_map, tracked_uuid),
                                         "frame " + std::to_string(result.frame), error))
        report_once(error);
    }
  }

 private:
  void report_once(const std::string& error) {
    if (error == last_error) return;
    say("mrt-live: " + error);
    last_error = error;
  }
};
#else
// Built without protobuf-c: the option parser refuses --publish and
// --publish-tracked, so there is nothing to open or send.
struct LivePublishers {
  bool open(const LiveOptions&, const ArenaTracker&, const mrt::tools::RigCalibration&, std::string&) { return true; }
  void send(const mrt::replay::FrameResult&, unsigned, uint64_t, uint64_t) {}
};
#endif

// Per camera, which frames went into arena frames and which into none:
// the timestamp and sequence number of its last frame used (0: none yet),
// and the span of sequence numbers that arrived while the tracker worked
// on the last arena frame.
struct FrameAccounting {
  std::vector<uint64_t> last_used, last_used_seq, busy_from, busy_to;

  explicit FrameAccounting(size_t cameras)
      : last_used(cameras, 0), last_used_seq(cameras, 0), busy_from(cameras, 0), busy_to(cameras, 0) {}

  // The arena frame made of `used` (null: a black tile).
  void count_match(const Match& match, const std::vector<const TileFrame*>& used, TrackerStats& stats) {
    for (size_t c = 0; c < used.size(); ++c) {
      if (!used[c]) {
        ++stats.unmatched[c].left_out;
        continue;
      }
      last_used[c] = match.picks[c].timestamp_ns;
      ++stats.used[c];
      // The frames of this camera between its last one used and this one
      // went into no arena frame: those superseded while the tracker was
      // busy, and those that found no partners in time. Frame s is
      // superseded when s + 1 arrives: busy when that was in the tracker's
      // last busy span (s itself may have come before it, while its round
      // was still incomplete), unpaired when it was before, while the
      // matcher waited for the other cameras.
      const uint64_t seq = match.picks[c].seq;
      UnmatchedFrames& u = stats.unmatched[c];
      if (last_used_seq[c] == 0) {
        u.edges += seq - 1;
      } else if (seq > last_used_seq[c] + 1) {
        const uint64_t skipped = seq - last_used_seq[c] - 1;
        // Successors s + 1 of the skipped s run over last_used + 2 .. seq.
        const uint64_t lo = std::max(last_used_seq[c] + 1, busy_from[c]);
        const uint64_t hi = std::min(seq, busy_to[c]);
        const uint64_t busy = std::min(skipped, hi > lo ? hi - lo : 0);
        u.busy += busy;
        u.unpaired += skipped - busy;
      }
      last_used_seq[c] = seq;
    }
  }
  void tracking_starts(const Cameras& cams) {
    for (size_t c = 0; c < cams.size(); ++c) busy_from[c] = cams[c]->latest_seq();
  }
  // Busy until here: tracking, recording, writing and sending the line.
  void tracking_done(const Cameras& cams) {
    for (size_t c = 0; c < cams.size(); ++c) busy_to[c] = cams[c]->latest_seq();
  }
  // At the end: frames after the last one used (or all, if none was) are edges.
  void count_edges(const Cameras& cams, TrackerStats& stats) const {
    for (size_t c = 0; c < cams.size(); ++c) {
      const uint64_t latest = cams[c]->latest_seq();
      stats.unmatched[c].edges += latest > last_used_seq[c] ? latest - last_used_seq[c] : 0;
    }
  }
};

// Reporting: the JSON line of an arena frame, mrt-replay's plus its
// latency and where the frame came from.
std::string pose_line(const mrt::replay::FrameResult& result, double latency_ms, uint64_t reference_ns,
                      const nlohmann::json& cams_json) {
  std::string text = mrt::replay::format_json_line(result);
  text.resize(text.size() - 2);  // "}\n"
  char lat[32];
  std::snprintf(lat, sizeof lat, "%.3f", latency_ms);
  text += ", \"latency_ms\": " + std::string(lat) + ", \"reference_ns\": " + std::to_string(reference_ns) +
          ", \"cameras\": " + cams_json.dump() + "}\n";
  return text;
}

// Teardown: the triggers and the cameras stopped, the frames they sent
// after their last arena frame counted.
void stop_session(SoftwareTrigger* trigger, Cameras& cams, const FrameAccounting& accounting, TrackerStats& stats) {
  if (trigger) {
    trigger->stop();
    stats.trigger.rounds = trigger->rounds();
    stats.trigger.late = trigger->late_rounds();
  }
  for (auto& c : cams) c->stop();
  accounting.count_edges(cams, stats);
}

// Reporting: the session's summary on stderr, which the camera threads share.
void print_summary(const std::string& summary) {
  std::lock_guard<std::mutex> l(g_err_mutex);
  std::fputs(summary.c_str(), stderr);
}

// Matching: which frames make the next arena frame. Every camera's newest
// frames matched within the tolerance their measured periods give; with
// every camera lost, an all-black frame at their rate, so the poses'
// consumers still get lines (as they get black tiles while some are lost).
// The first arena frame waits for every camera's first frame (at most
// --lost-after), so that it is whole.
class ArenaMatcher {
 public:
  ArenaMatcher(Cameras& cams, const LiveOptions& o, bool camera_clock, int64_t t0)
      : cams_(cams), o_(o), camera_clock_(camera_clock), t0_(t0) {
    for (auto& c : cams) nominal_period_.push_back(c->frequency() > 0 ? 1.0 / c->frequency() : 0);
  }

  // When a late camera will be left out (0: none is waited for): no frame
  // arrival wakes the loop for it.
  int64_t retry_at() const { return retry_at_; }

  // nullopt: no arena frame now. The tolerance and period in use go to stats.
  std::optional<Match> next(int64_t now, int64_t last_arena_ns, const FrameAccounting& accounting,
                            TrackerStats& stats) {
    std::vector<std::vector<Candidate>> lists;
    bool all_have = true;
    for (auto& c : cams_) {
      lists.push_back(c->candidates(camera_clock_));
      all_have = all_have && !lists.back().empty();
    }
    if (!started_) {
      if (!all_have && now - t0_ < static_cast<int64_t>(o_.lost_after_s * 1e9)) return std::nullopt;
      started_ = true;
    }
    std::vector<double> measured;
    for (auto& c : cams_) measured.push_back(c->measured_period_s(camera_clock_));
    const MatchTiming timing = match_timing(measured, nominal_period_, o_.tolerance_ms);
    stats.tolerance_ms = static_cast<double>(timing.tolerance_ns) * 1e-6;
    stats.period_ms = timing.period_s * 1e3;
    // A camera that missed a frame (a trigger let pass, a stall) is left
    // out of the arena frame the others make once its next frame is late.
    auto match = match_frames(lists, timing.tolerance_ns, accounting.last_used, now, timing.stale_ns,
                              timing.late_camera_ns, &retry_at_);
    if (match) return match;
    // Every camera lost: black frames at the cameras' rate, 10 a second
    // when it is unknown.
    const double black_period_s = timing.period_s > 0 ? timing.period_s : 0.1;
    if (any_fresh_camera(lists, now, timing.stale_ns) ||
        now - last_arena_ns < static_cast<int64_t>(black_period_s * 1e9))
      return std::nullopt;
    match = Match{};
    match->picks.assign(cams_.size(), Candidate{-1, 0, 0, 0});
    ++stats.black_frames;
    return match;
  }

 private:
  Cameras& cams_;
  const LiveOptions& o_;
  const bool camera_clock_;
  const int64_t t0_;
  std::vector<double> nominal_period_;
  bool started_ = false;
  int64_t retry_at_ = 0;
};

// The tiles of a match, pinned in their cameras' slots while the tracker
// and the recorder read them (a camera thread does not write a pinned
// slot); unpinned by release() or when this goes, on every way out.
class PinnedTiles {
 public:
  PinnedTiles(Cameras& cams, const Match& match) : cams_(cams), match_(match), used_(cams.size(), nullptr) {
    for (size_t c = 0; c < cams.size(); ++c) {
      if (match.picks[c].slot < 0) continue;
      used_[c] = cams[c]->pin(match.picks[c]);
      all_ = all_ && used_[c];
    }
  }
  ~PinnedTiles() { release(); }
  PinnedTiles(const PinnedTiles&) = delete;
  PinnedTiles& operator=(const PinnedTiles&) = delete;

  // False when a camera overwrote a picked slot before it was pinned: then
  // the frames are matched again.
  bool all() const { return all_; }
  // Per camera its frame, null for a black tile; valid until release().
  const std::vector<const TileFrame*>& used() const { return used_; }
  void release() {
    for (size_t c = 0; c < cams_.size() && !released_; ++c)
      if (used_[c]) cams_[c]->unpin(match_.picks[c].slot);
    released_ = true;
  }

 private:
  Cameras& cams_;
  const Match& match_;
  std::vector<const TileFrame*> used_;
  bool all_ = true, released_ = false;
};

// What the arena frame is made of, read while its tiles are pinned: the
// tiles (black where a camera gave none), the newest arrival (for the
// latency; 0 for an all-black frame) and the newest capture times on the
// host's and the cameras' clocks (for the tracks and the SSL packets).
struct ArenaCapture {
  std::vector<const uint8_t*> tiles;
  int64_t newest_arrival_ns = 0;
  uint64_t host_ns = 0, camera_ns = 0;
};

ArenaCapture capture_of(const std::vector<const TileFrame*>& used, const std::vector<uint8_t>& black) {
  ArenaCapture a;
  a.tiles.resize(used.size());
  for (size_t c = 0; c < used.size(); ++c) {
    a.tiles[c] = used[c] ? used[c]->pixels.data() : black.data();
    if (!used[c]) continue;
    a.newest_arrival_ns = std::max(a.newest_arrival_ns, used[c]->arrival_steady_ns);
    a.host_ns = std::max(a.host_ns, used[c]->host_ns);
    a.camera_ns = std::max(a.camera_ns, used[c]->camera_ns);
  }
  return a;
}

// What becomes of an arena frame: tracked, recorded (--record), filtered
// into tracks (--track), written as a JSON line and published (--publish,
// --publish-tracked); the session's figures counted.
class ArenaFrameSink {
 public:
  ArenaFrameSink(const LiveOptions& o, ArenaTracker& tracker, SessionRecorder* recorder,
                 mrt::replay::TrackStage* tracks, FILE* out, LivePublishers& publishers)
      : o_(o), tracker_(tracker), recorder_(recorder), tracks_(tracks), out_(out), publishers_(publishers) {}

  // False with `error` set when the tracker, the recording, the filter or
  // the output failed; the tiles are unpinned either way.
  bool take(const Match& match, PinnedTiles& pinned, const std::vector<uint8_t>& black, TrackerStats& stats,
            std::string& error) {
    const ArenaCapture capture = capture_of(pinned.used(), black);
    mrt_frame_info info{};
    mrt_timings timings{};
    if (!tracker_.track(capture.tiles, poses_, info, timings, error)) return false;
    last_arena_ns_ = steady_ns();
    const uint64_t index = stats.frames;
    mrt::replay::FrameResult result;
    result.frame = index;
    result.source = frame_name(index);
    result.poses = poses_;
    result.flags = info.flags;
    result.total_ms = timings.total_ms;
    const nlohmann::json cams_json = camera_meta(pinned.used());
    if (recorder_) {
      nlohmann::json meta = {{"frame", index}, {"source", result.source},
                             {"reference_ns", match.reference_ns}, {"cameras", cams_json}};
      if (!recorder_->write(result.source, capture.tiles,
                            tracker_.merges() ? tracker_.merged() : std::vector<uint8_t>{}, meta.dump(), error))
        return false;
    }
    pinned.release();
    // At the newest tile's host capture time (a recording's frames.jsonl
    // keeps it, so mrt-replay --track times the frames alike).
    if (tracks_ && !tracks_->add(result, static_cast<double>(capture.host_ns) * 1e-9, error)) return false;
    // All-black frames came from no camera: they have no latency.
    const double latency_ms =
        capture.newest_arrival_ns ? static_cast<double>(steady_ns() - capture.newest_arrival_ns) * 1e-6 : 0;
    const std::string text = pose_line(result, latency_ms, match.reference_ns, cams_json);
    if (std::fputs(text.c_str(), out_) < 0 || std::fflush(out_) != 0) {
      error = (o_.output.empty() ? std::string("stdout") : o_.output) + ": write failed: " + std::strerror(errno);
      return false;
    }
    publishers_.send(result, o_.publish.camera_id, capture.host_ns, capture.camera_ns);
    ++stats.frames;
    stats.track_ms_sum += timings.total_ms;
    if (capture.newest_arrival_ns) {
      stats.latency_ms.push_back(latency_ms);
      stats.all_latency_ms.push_back(latency_ms);
    }
    return true;
  }

  // When the last arena frame was tracked (the session's start before one).
  int64_t last_arena_ns() const { return last_arena_ns_; }
  void set_last_arena_ns(int64_t t) { last_arena_ns_ = t; }

 private:
  const LiveOptions& o_;
  ArenaTracker& tracker_;
  SessionRecorder* recorder_;
  mrt::replay::TrackStage* tracks_;
  FILE* out_;
  LivePublishers& publishers_;
  std::vector<mrt_pose> poses_;  // reused frame to frame
  int64_t last_arena_ns_ = 0;
};

}  // namespace

int run_live(const LiveOptions& o, const std::atomic<bool>& stop) {
  FrameSignal signal;
  std::vector<std::unique_ptr<CameraChannel>> cams;
  for (size_t c = 0; c < o.cameras.size(); ++c)
    cams.push_back(std::make_unique<CameraChannel>(static_cast<int>(c), o.cameras[c], o.camera,
                                                   o.lost_after_s, signal,
                                                   [](const std::string& m) { say("mrt-live: " + m); }));
  // The cameras stop (and their threads end) on every way out.
  struct StopAll {
    std::vector<std::unique_ptr<CameraChannel>>& c;
    ~StopAll() {
      for (auto& x : c) x->stop();
    }
  } stop_all{cams};

  std::string error;
  if (!start_cameras(o, cams, error)) return fail(error);
  const int tw = cams[0]->width(), th = cams[0]->height();
  // The rig outlives the tracker and the publisher that were given it.
  mrt::tools::RigCalibration rig_file;
  mrt::tools::RigForApi rig;
  if (!o.calibration.empty() && !read_rig(o, cams, rig_file, rig, error)) return fail(error);
  ArenaTracker tracker;
  if (!open_tracker(o, tw, th, o.calibration.empty() ? nullptr : &rig, tracker, error)) return fail(error);

  std::unique_ptr<SessionRecorder> recorder;
  if (!o.record_dir.empty()) {
    recorder = std::make_unique<SessionRecorder>();
    if (!recorder->open(o, tw, th, error)) return fail(error);
    say("mrt-live: recording to " + o.record_dir + "; replay with: " + recorder->replay_command());
  }
  std::unique_ptr<mrt::replay::TrackStage> tracks;  // --track
  if (o.track) {
    tracks = std::make_unique<mrt::replay::TrackStage>();
    // A calibrated rig's poses are tracked on the field, in mm.
    const bool field = tracker.calibrated();
    if (!tracks->open(field ? mrt::tools::field_filter_defaults() : o.filter, field, error)) return fail(error);
  }
  LivePublishers publishers;
  if (!publishers.open(o, tracker, rig_file, error)) return fail(error);
  FILE* out = nullptr;
  if (!open_output(o, out, error)) return fail(error);
  // From here frames come: the cores are kept from sleeping between them
  // (core_keep_awake.hpp says why), until the session's end.
  const mrt::tools::CoreKeepAwake keep_awake(o.keep_awake < 0 ? mrt::tools::CoreKeepAwake::available_cpus()
                                                             : o.keep_awake);
  if (!keep_awake.error().empty())
    say("mrt-live: --keep-awake: " + keep_awake.error() + "; the cores may sleep between frames");
  struct CloseOut {
    FILE* f;
    ~CloseOut() {
      if (f != stdout) std::fclose(f);
    }
  } close_out{out};

  // Timestamps to match: the cameras' clocks when all of them run IEEE
  // 1588 (or the user says so), else the host's arrival times.
  bool all_ptp = true;
  for (auto& c : cams) all_ptp = all_ptp && c->ptp();
  const bool camera_clock = o.match_clock == LiveOptions::MatchClock::kCamera ||
                            (o.match_clock == LiveOptions::MatchClock::kAuto && all_ptp);
  const std::vector<uint8_t> black(static_cast<size_t>(tw) * th, 0);

  auto counters = [&] {
    std::vector<ChannelCounters> v;
    for (auto& c : cams) v.push_back(c->counters());
    return v;
  };
  std::unique_ptr<SoftwareTrigger> trigger;
  if (o.camera.trigger == CameraSettings::Trigger::kSoftware) {
    std::vector<CameraChannel*> raw;
    for (auto& c : cams) raw.push_back(c.get());
    trigger = std::make_unique<SoftwareTrigger>(raw, o.camera.frequency,
                                                [](const std::string& m) { say("mrt-live: " + m); });
  }
  const int64_t t0 = steady_ns();
  const int64_t end = o.duration_s > 0 ? t0 + static_cast<int64_t>(o.duration_s * 1e9) : INT64_MAX;
  int64_t next_status = t0 + 1000000000;
  int64_t last_status = t0;
  StatusReporter status(counters());
  TrackerStats stats;
  stats.used.assign(cams.size(), 0);
  stats.unmatched.assign(cams.size(), UnmatchedFrames{});
  stats.clock = camera_clock ? "camera (IEEE 1588)" : "host";
  stats.trigger.on = trigger != nullptr;
  stats.trigger.frequency = o.camera.frequency;
  if (trigger) {
    trigger->start();
    for (auto& c : cams) c->watch_silence_from(steady_ns());
  }
  uint64_t seen_generation = 0;
  FrameAccounting accounting(cams.size());
  ArenaMatcher matcher(cams, o, camera_clock, t0);
  ArenaFrameSink sink(o, tracker, recorder.get(), tracks.get(), out, publishers);
  sink.set_last_arena_ns(t0);
  int rc = 0;
  // With --trigger software the triggers stop at the end, and the frames
  // of the last rounds (still on their way) are waited for, at most two
  // periods: every trigger sent then had its chance to become an arena frame.
  int64_t session_end = 0, loop_end = end;
  while (!stop) {
    if (steady_ns() >= loop_end) {
      if (session_end) break;
      session_end = steady_ns();
      if (!trigger) break;
      trigger->stop();
      loop_end = session_end + static_cast<int64_t>(std::max(0.2, 2.0 / o.camera.frequency) * 1e9);
    }
    {
      std::unique_lock<std::mutex> l(signal.m);
      // 20 ms at most, less when a late camera is to be left out sooner.
      auto wait = std::chrono::nanoseconds(std::chrono::milliseconds(20));
      if (const int64_t due = matcher.retry_at(); due > 0)
        wait = std::min(wait, std::chrono::nanoseconds(std::max<int64_t>(0, due - steady_ns())));
      signal.cv.wait_for(l, wait, [&] { return signal.generation != seen_generation; });
      seen_generation = signal.generation;
    }
    const int64_t now = steady_ns();
    if (trigger) {
      stats.trigger.rounds = trigger->rounds();
      stats.trigger.late = trigger->late_rounds();
    }
    if (now >= next_status) {
      auto line = status.line(static_cast<double>(now - t0) * 1e-9,
                              static_cast<double>(now - last_status) * 1e-9, counters(), stats);
      if (!o.quiet) say(line);
      last_status = now;
      next_status += 1000000000;
      if (next_status < now) next_status = now + 1000000000;
    }
    const std::optional<Match> match = matcher.next(now, sink.last_arena_ns(), accounting, stats);
    if (!match) continue;
    PinnedTiles pinned(cams, *match);
    if (!pinned.all()) continue;  // a camera overwrote a slot meanwhile: match again
    accounting.count_match(*match, pinned.used(), stats);
    accounting.tracking_starts(cams);
    if (!sink.take(*match, pinned, black, stats, error)) {
      rc = fail(error);
      break;
    }
    // Busy until here: tracking, recording, writing and sending the line.
    accounting.tracking_done(cams);
  }
  // The session ends here: rates count to now, the frames that come while
  // the cameras stop are counted but are no part of them.
  if (!session_end) session_end = steady_ns();  // stopped by a signal or an error
  const double elapsed = static_cast<double>(session_end - t0) * 1e-9;
  stop_session(trigger.get(), cams, accounting, stats);
  std::string summary = status.summary(elapsed, counters(), stats);
#if MRT_LIVE_PUBLISH
  if (publishers.publisher)
    summary += "  publish: " + std::to_string(publishers.publisher->packets_sent()) + " SSL-Vision packets sent\n";
#endif
  print_summary(summary);
  return rc;
}

}  // namespace mrt::live

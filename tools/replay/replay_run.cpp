#include "replay_run.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "bounded_queue.hpp"
#include "frame_stream.hpp"
#include "likely_cause.hpp"
#include "overlay_writer.hpp"
#include "pose_writer.hpp"
#include "capture_times.hpp"
#include "track_stage.hpp"
#include "progress.hpp"
#include "rig_api.hpp"
#include "field_filter.hpp"
#include "rig_file.hpp"
#include "tracking_tally.hpp"
#include "truth_scoring.hpp"
#if MRT_REPLAY_PUBLISH
#include <chrono>

#include "ssl_publisher.hpp"
#include "detection_sender.hpp"
#include "tracked_packet.hpp"
#endif

namespace mrt::replay {
namespace {

// A few frames of read-ahead hide file reading and decoding behind tracking;
// more would only cost memory (a 2048 x 2048 frame is 4 MiB).
constexpr size_t kReadAhead = 4;
constexpr size_t kOutputQueue = 4;

struct ReadItem {
  Frame frame;
  std::string error;  // set: the reader stopped here
};

struct TrackedItem {
  Frame frame;
  FrameResult result;
  mrt_timings timings{};
};

// The first failure of any stage; later ones are consequences of it.
class FirstError {
 public:
  void set(const std::string& e) {
    std::lock_guard<std::mutex> lock(m_);
    if (error_.empty()) error_ = e;
  }
  std::string get() {
    std::lock_guard<std::mutex> lock(m_);
    return error_;
  }

 private:
  std::mutex m_;
  std::string error_;
};

std::string mrt_error(const std::string& what, mrt_status s) {
  std::string e = what + ": " + mrt_status_string(s);
  const char* detail = mrt_last_error();
  if (detail && *detail) e += ": " + std::string(detail);
  return e;
}

void read_frames(FrameStream& stream, BoundedQueue<ReadItem>& queue) {
  for (;;) {
    ReadItem item;
    ReadStatus s = stream.next(item.frame, item.error);
    if (s == ReadStatus::kEnd) break;
    if (s == ReadStatus::kError && item.error.empty()) item.error = "unreadable frame";
    const bool stop = s == ReadStatus::kError;
    if (!queue.push(std::move(item)) || stop) break;
  }
  queue.close();
}

// Everything after tracking runs on one thread, in frame order.
struct OutputStage {
  PoseWriter poses;
  std::unique_ptr<OverlayWriter> overlay;
  std::unique_ptr<TruthScoring> truth;
  std::unique_ptr<Progress> progress;
  std::unique_ptr<TrackStage> tracks;  // --track
  double fps = 30;                     // --fps: frame n was taken at n / fps, unless
  std::optional<CaptureTimes> capture; // a recording's frames.jsonl gives its capture time

  // The time --track filters a frame at.
  bool frame_time(const FrameResult& r, double& t, std::string& e) const {
    if (!capture) {
      t = double(r.frame) / fps;
      return true;
    }
    const std::optional<double> s = capture->seconds(r.source);
    if (!s) {
      e = "--track: " + capture->path() + " has no capture time for " + r.source;
      return false;
    }
    t = *s;
    return true;
  }
  TrackingTally tally;
#if MRT_REPLAY_PUBLISH
  std::unique_ptr<publish::SslPublisher> publisher;
  publish::FieldMapping mapping;
  unsigned camera_id = 0;
  uint64_t publish_failures = 0;

  // One packet per frame, stamped as it leaves: a replay has no capture
  // clock, and clients compare t_capture with t_sent.
  // With --calibration, one packet per rig camera and the rig's geometry
  // (detection_sender.hpp).
  std::unique_ptr<publish::DetectionSender> sender;
  void send(const FrameResult& r) {
    publish::DetectionFrame f;
    f.frame_number = static_cast<uint32_t>(r.frame);
    f.t_capture = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    f.camera_id = camera_id;
    f.robots = r.poses;
    std::string e;
    if (!sender->send(f, mapping, e)) ++publish_failures;  // the network must not stop a replay
  }

  // --publish-tracked: the frame's tracks as a TrackerWrapperPacket, stamped
  // with the send time as the detection packets are.
  std::unique_ptr<publish::SslPublisher> tracked_publisher;
  std::string tracked_uuid;
  const publish::FieldMapping field_mapping = publish::FieldMapping::field_units();
  void send_tracked(const FrameResult& r) {
    publish::TrackedFrameOut f;
    f.frame_number = static_cast<uint32_t>(r.frame);
    f.timestamp = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    f.tracks = r.tracks;
    std::string e;
    // Tracks of a calibrated rig are field mm already.
    const publish::FieldMapping& map = r.tracks_in_field ? field_mapping : mapping;
    if (!tracked_publisher->send_bytes(publish::encode_tracker_packet(f, map, tracked_uuid),
                                       "frame " + std::to_string(r.frame), e))
      ++publish_failures;
  }
#endif

  void run(BoundedQueue<TrackedItem>& queue, FirstError& failure) {
    while (auto item = queue.pop()) {
      std::string e;
      double t = 0;
      bool ok = !tracks || (frame_time(item->result, t, e) && tracks->add(item->result, t, e));
      ok = ok && poses.write(item->result, e);
      if (ok && overlay) ok = overlay->write(item->frame, item->result, e);
      if (ok && truth) ok = truth->add(item->result.source, item->result.poses, e);
#if MRT_REPLAY_PUBLISH
      if (ok && publisher) send(item->result);
      if (ok && tracked_publisher) send_tracked(item->result);
#endif
      if (!ok) {
        failure.set(e);
        queue.cancel();
        return;
      }
      tally.add(item->result);
      progress->frame_done(item->timings);
    }
  }
};

class TrackerHandles {
 public:
  ~TrackerHandles() {
    for (mrt_tracker* t : trackers) mrt_tracker_destroy(t);
    if (context) mrt_context_destroy(context);
  }
  mrt_context* context = nullptr;
  std::vector<mrt_tracker*> trackers;
};

bool track(mrt_tracker* tracker, const Frame& frame, std::vector<mrt_pose>& poses,
           mrt_frame_info& info, std::string& error) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    size_t count = 0;
    mrt_status s;
    if (frame.per_camera) {
      // One frame per rig camera, each its own view (--calibration).
      std::vector<const uint8_t*> frames;
      std::vector<size_t> strides, sizes;
      for (const Mosaic& m : frame.parts) {
        frames.push_back(m.pixels.data());
        strides.push_back(size_t(m.width));
        sizes.push_back(m.pixels.size());
      }
      s = mrt_track_cameras(tracker, frames.data(), strides.data(), sizes.data(), frames.size(), poses.data(),
                            poses.size(), &count, &info);
    } else if (frame.tiled()) {
      const uint8_t* tiles[4];
      for (int c = 0; c < 4; ++c) tiles[c] = frame.parts[c].pixels.data();
      s = mrt_track_tiles(tracker, tiles, frame.parts[0].width, frame.parts[0].pixels.size(),
                          poses.data(), poses.size(), &count, &info);
    } else {
      s = mrt_track_frame(tracker, frame.parts[0].pixels.data(), frame.parts[0].pixels.size(),
                          poses.data(), poses.size(), &count, &info);
    }
    if (s == MRT_SUCCESS) {
      poses.resize(count);
      return true;
    }
    // The array starts at max_robots, so this should not happen; if it does,
    // track again with room for all rather than silently drop robots.
    if (s == MRT_CAPACITY_TOO_SMALL && attempt == 0) {
      poses.resize(count);
      continue;
    }
    error = mrt_error(frame.source + ": tracking failed", s);
    return false;
  }
  error = frame.source + ": tracking failed: the robot count kept growing";
  return false;
}

// The clusters the tracker's last call rejected, each with where it was
// and its fitted radius, for --explain and the summary's likely cause.
bool fetch_rejections(mrt_tracker* tracker, std::vector<mrt_rejection>& out, std::string& error) {
  size_t count = 0;
  mrt_status s = mrt_tracker_rejections(tracker, out.data(), out.size(), &count);
  if (s == MRT_CAPACITY_TOO_SMALL) {
    out.resize(count);
    s = mrt_tracker_rejections(tracker, out.data(), out.size(), &count);
  }
  if (s != MRT_SUCCESS) {
    error = mrt_error("cannot read the rejected clusters", s);
    return false;
  }
  out.resize(count);
  return true;
}

// One tracker and its thread. Frames are dealt to the lanes round-robin and
// collected round-robin, so frame i + 1's upload and kernels overlap frame
// i's pose decoding while the output keeps input order.
struct Lane {
  mrt_tracker* tracker = nullptr;
  BoundedQueue<ReadItem> in{1};
  BoundedQueue<TrackedItem> out{1};
  std::thread thread;

  void run(const mrt_params& params, bool keep_pixels, FirstError& failure) {
    std::vector<mrt_pose> poses;
    while (auto item = in.pop()) {
      TrackedItem t;
      poses.assign(static_cast<size_t>(params.max_robots), mrt_pose{});
      mrt_frame_info info{};
      std::string e;
      if (!track(tracker, item->frame, poses, info, e)) {
        failure.set(e);
        break;
      }
      if (!fetch_rejections(tracker, t.result.rejections, e)) {
        failure.set(item->frame.source + ": " + e);
        break;
      }
      mrt_tracker_timings(tracker, &t.timings);
      t.result.frame = item->frame.index;
      t.result.source = item->frame.source;
      t.result.poses = poses;
      t.result.flags = info.flags;
      t.result.info = info;
      t.result.total_ms = t.timings.total_ms;
      // Without an overlay the pixels are not needed downstream.
      if (keep_pixels) t.frame = std::move(item->frame);
      if (!out.push(std::move(t))) break;
    }
    out.close();
    in.cancel();  // a dealer blocked on this lane gives up instead of waiting forever
  }
};

// Set-up: the truth, overlay, track and pose writers the options ask for.
bool open_outputs(const ReplayOptions& options, OutputStage& out, std::string& error) {
  if (!options.truth_dir.empty()) {
    out.truth = std::make_unique<TruthScoring>();
    if (!out.truth->open(options.truth_dir, error)) return false;
  }
  if (!options.overlay.empty()) {
    out.overlay = std::make_unique<OverlayWriter>();
    if (!out.overlay->open(options.overlay, options.tracker.params.bayer, options.tracker.params.radius_px,
                           options.overlay_crop, options.explain, error))
      return false;
  }
  if (options.track) {
    out.tracks = std::make_unique<TrackStage>();
    // A calibrated rig's poses are tracked on the field, in mm: their pixels
    // belong to several cameras.
    const bool field = !options.calibration.empty();
    if (!out.tracks->open(field ? tools::field_filter_defaults() : options.filter, field, error)) return false;
    out.fps = options.fps;
    out.capture = CaptureTimes::of_inputs(options.inputs, error);
    if (!error.empty()) return false;
  }
  return out.poses.open(options.output, options.csv, error);
}

// Set-up: the OpenCL context (its kernel build runs while the reader
// fetches frame 0).
bool open_context(const ReplayOptions& options, TrackerHandles& h, std::string& error) {
  const char* spec = options.tracker.device.empty() ? nullptr : options.tracker.device.c_str();
  const mrt_status s = mrt_context_create(spec, &h.context);
  if (s == MRT_SUCCESS) return true;
  error = mrt_error("cannot open OpenCL device '" +
                        (options.tracker.device.empty() ? std::string("default") : options.tracker.device) + "'",
                    s);
  return false;
}

// Set-up: one tracker per --inflight lane, sized by the first frame (or,
// with --calibration, by the rig read into rig_file / rig, which the caller
// keeps for the trackers and the publisher). `params` is what they got.
bool make_trackers(const ReplayOptions& options, const Frame& first, OutputStage& out, TrackerHandles& h,
                   tools::RigCalibration& rig_file, tools::RigForApi& rig, mrt_params& params, std::string& error) {
  params = options.tracker.params;
  // --calibration: each tracker tracks every camera's frame through the rig
  // (the frame size below only makes the tracker; the cameras' come from the rig).
  if (!options.calibration.empty()) {
    if (!tools::read_rig_file(options.calibration, rig_file, error)) return false;
    if (rig_file.cameras.size() != options.inputs.size()) {
      error = options.calibration + " has " + std::to_string(rig_file.cameras.size()) + " cameras but " +
              std::to_string(options.inputs.size()) + " inputs were given (one per camera, in its order)";
      return false;
    }
    tools::rig_for_api(rig_file, rig);
    if (out.overlay) out.overlay->set_rig(rig_file);
    params.width = first.parts[0].width;
    params.height = first.parts[0].height;
  } else {
    params.width = first.arena_width();
    params.height = first.arena_height();
  }
  params.stride = params.width;
  for (int i = 0; i < std::max(1, options.inflight); ++i) {
    mrt_tracker* t = nullptr;
    mrt_status s = mrt_tracker_create(h.context, &params, &t);
    if (s != MRT_SUCCESS) {
      error = mrt_error("cannot create a tracker for " + std::to_string(params.width) + " x " +
                            std::to_string(params.height) + " frames",
                        s);
      return false;
    }
    h.trackers.push_back(t);
    if (!options.calibration.empty() && (s = mrt_tracker_set_calibration(t, &rig.rig)) != MRT_SUCCESS) {
      error = mrt_error(options.calibration + ": the library refused the rig", s);
      return false;
    }
  }
  return true;
}

#if MRT_REPLAY_PUBLISH
// Set-up: the --publish and --publish-tracked senders; uncalibrated poses
// are mapped about the arena centre unless --publish-origin says otherwise.
bool open_publishers(const ReplayOptions& options, const mrt_params& params, const tools::RigCalibration& rig_file,
                     OutputStage& out, std::string& error) {
  out.mapping = options.publish.mapping;
  if (!options.publish.origin_given) {
    out.mapping.origin_x = params.width / 2.0;
    out.mapping.origin_y = params.height / 2.0;
  }
  if (options.publish.target) {
    out.publisher = std::make_unique<publish::SslPublisher>();
    if (!out.publisher->open(*options.publish.target, error)) return false;
    out.camera_id = options.publish.camera_id;
    out.sender = std::make_unique<publish::DetectionSender>(*out.publisher,
                                                             options.calibration.empty() ? nullptr : &rig_file);
  }
  if (options.publish.tracked_target) {
    out.tracked_publisher = std::make_unique<publish::SslPublisher>();
    if (!out.tracked_publisher->open(*options.publish.tracked_target, error)) return false;
    out.tracked_uuid = publish::random_uuid();
  }
  return true;
}
#endif

// The threads: one lane per tracker, a collector putting their results
// back in frame order and the output stage's writer, fed by dealing the
// reader's frames (from `first` on) to the lanes round-robin. Returns when
// all have finished; the first failure is in `failure`.
void track_all(const TrackerHandles& h, const mrt_params& params, std::optional<ReadItem> first,
               BoundedQueue<ReadItem>& read_queue, OutputStage& out, FirstError& failure) {
  BoundedQueue<TrackedItem> out_queue(kOutputQueue);
  std::thread writer([&] { out.run(out_queue, failure); });

  std::vector<std::unique_ptr<Lane>> lanes;
  for (mrt_tracker* t : h.trackers) {
    lanes.push_back(std::make_unique<Lane>());
    lanes.back()->tracker = t;
  }
  for (auto& lane : lanes)
    lane->thread = std::thread([&, l = lane.get()] { l->run(params, out.overlay != nullptr, failure); });
  // Collects the lanes' results in dealing order for the output stage.
  std::thread collector([&] {
    for (size_t i = 0;; ++i) {
      std::optional<TrackedItem> t = lanes[i % lanes.size()]->out.pop();
      if (!t || !out_queue.push(std::move(*t))) break;
    }
    out_queue.close();
    for (auto& lane : lanes) lane->out.cancel();
  });

  size_t dealt = 0;
  for (std::optional<ReadItem> item = std::move(first); item; item = read_queue.pop()) {
    if (!item->error.empty()) {
      failure.set(item->error);
      break;
    }
    if (!lanes[dealt++ % lanes.size()]->in.push(std::move(*item))) break;  // that lane failed
  }
  for (auto& lane : lanes) lane->in.close();
  for (auto& lane : lanes) lane->thread.join();
  collector.join();
  writer.join();
}

// Teardown: the overlay finished and the poses committed, only after every
// frame went well.
bool finish_outputs(OutputStage& out, std::string& error) {
  if (out.overlay && !out.overlay->finish(error)) return false;
  if (!out.poses.commit(error)) return false;
  out.progress->finish();
  return true;
}

// Reporting: the summary, the packets sent and the score on `err`, the
// score also to --truth-json.
bool report(const ReplayOptions& options, OutputStage& out, FILE* err, std::string& error) {
  if (!options.quiet) {
    std::string summary = format_tally(out.tally);
    if (const std::string cause = likely_cause(out.tally, options.tracker.params); !cause.empty())
      summary += cause + "\n";
    std::fputs(summary.c_str(), err);
  }
#if MRT_REPLAY_PUBLISH
  if (out.publisher && !options.quiet)
    std::fprintf(err, "published %llu SSL-Vision packets (%llu send failures)\n",
                 static_cast<unsigned long long>(out.publisher->packets_sent()),
                 static_cast<unsigned long long>(out.publish_failures));
  if (out.tracked_publisher && !options.quiet)
    std::fprintf(err, "published %llu SSL tracked packets\n",
                 static_cast<unsigned long long>(out.tracked_publisher->packets_sent()));
#endif
  if (out.truth) {
    tools::Summary summary;
    if (!out.truth->finish(summary, error)) return false;
    if (!options.quiet) std::fprintf(err, "%s", format_score_text(summary).c_str());
    if (!options.truth_json.empty() && !write_score_json(options.truth_json, summary, error)) return false;
  }
  return true;
}

}  // namespace

int run_replay(const ReplayOptions& options, FILE* err) {
  auto fail = [&](const std::string& e) {
    std::fprintf(err, "mrt-replay: error: %s\n", e.c_str());
    return 1;
  };
  std::string error;
  auto stream = FrameStream::open(options.inputs, options.tiles, !options.calibration.empty(), error);
  if (!stream) return fail(error);

  OutputStage out;
  if (!open_outputs(options, out, error)) return fail(error);

  const std::optional<size_t> total = stream->frame_count();
  BoundedQueue<ReadItem> read_queue(kReadAhead);
  std::thread reader([&] { read_frames(*stream, read_queue); });
  // Joins the reader on every way out, after telling it to stop.
  struct ReaderJoin {
    BoundedQueue<ReadItem>& q;
    std::thread& t;
    ~ReaderJoin() {
      q.cancel();
      if (t.joinable()) t.join();
    }
  } reader_join{read_queue, reader};

  TrackerHandles h;
  if (!open_context(options, h, error)) return fail(error);
  std::optional<ReadItem> first = read_queue.pop();
  if (!first) return fail("the input holds no frames");
  if (!first->error.empty()) return fail(first->error);

  // The rig outlives the trackers and the publisher that were given it.
  tools::RigCalibration rig_file;
  tools::RigForApi rig;
  mrt_params params;
  if (!make_trackers(options, first->frame, out, h, rig_file, rig, params, error)) return fail(error);
#if MRT_REPLAY_PUBLISH
  if (!open_publishers(options, params, rig_file, out, error)) return fail(error);
#endif
  out.progress = std::make_unique<Progress>(err, ::isatty(::fileno(err)) == 1, options.quiet, total);

  FirstError failure;
  track_all(h, params, std::move(first), read_queue, out, failure);
  error = failure.get();
  if (!error.empty()) return fail(error);
  if (!finish_outputs(out, error) || !report(options, out, err, error)) return fail(error);
  return 0;
}

}  // namespace mrt::replay

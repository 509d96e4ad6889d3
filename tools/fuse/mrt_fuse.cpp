// mrt-fuse: one track set from several hosts' cameras (issue 13, "several
// hosts, one world"). Each host runs mrt-live on its own cameras and
// publishes SSL-Vision detection packets; mrt-fuse reads them all, gathers
// the frames of one instant (world_frame.hpp), merges robots seen twice in
// overlaps, tracks with libmrt's filter in field mm and publishes SSL
// TrackerWrapperPackets: the SSL way, on the existing wire formats.
#include <csignal>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "detection_receiver.hpp"
#include "fuse_options.hpp"
#include "mrt/mrt.h"
#include "ssl_publisher.hpp"
#include "tool_exit.hpp"
#include "tracked_packet.hpp"
#include "world_frame.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

double rounded(double v, double unit) { return std::isfinite(v) ? std::round(v / unit) * unit : NAN; }

nlohmann::json number(double v, double unit) {
  return std::isfinite(v) ? nlohmann::json(rounded(v, unit)) : nlohmann::json(nullptr);
}

const char* color_name(mrt_color c) { return c == MRT_COLOR_BLUE ? "blue" : "red"; }

struct Tally {
  uint64_t packets = 0, bad_packets = 0, camera_frames = 0, world_frames = 0, merged = 0;
  std::set<uint32_t> cameras;
};

class Fuser {
 public:
  Fuser(const mrt::fuse::FuseOptions& opt, mrt_filter* filter, mrt::publish::SslPublisher* pub)
      : opt_(opt), filter_(filter), pub_(pub), uuid_(mrt::publish::random_uuid()) {}

  bool process(const mrt::fuse::WorldFrame& w, Tally& tally, std::string& error) {
    const mrt::fuse::MergedFrame merged = mrt::fuse::merge_cameras(w, opt_.merge);
    tally.merged += merged.merged;
    double t = w.t_capture;
    if (started_ && !(t > last_t_)) t = last_t_ + 1e-6;  // the filter needs increasing times
    started_ = true;
    last_t_ = t;
    if (mrt_filter_update(filter_, merged.robots.data(), merged.robots.size(), t) != MRT_SUCCESS) {
      error = std::string("filter: ") + mrt_last_error();
      return false;
    }
    size_t n = 0;
    tracks_.resize(256);
    mrt_status s;
    while ((s = mrt_filter_tracks(filter_, tracks_.data(), tracks_.size(), &n)) == MRT_CAPACITY_TOO_SMALL)
      tracks_.resize(n);
    if (s != MRT_SUCCESS) {
      error = std::string("filter: ") + mrt_last_error();
      return false;
    }
    tracks_.resize(n);
    const uint32_t frame = static_cast<uint32_t>(tally.world_frames++);
    if (pub_) {
      mrt::publish::TrackedFrameOut out;
      out.frame_number = frame;
      out.timestamp = t;
      out.tracks = tracks_;
      std::string why;
      // A send failure is reported, not fatal: a busy network must not stop tracking.
      if (!pub_->send_bytes(mrt::publish::encode_tracker_packet(out, mrt::publish::FieldMapping::field_units(), uuid_),
                            "world frame " + std::to_string(frame), why))
        std::fprintf(stderr, "mrt-fuse: warning: %s\n", why.c_str());
    }
    if (opt_.json) print_line(frame, t, w, merged);
    return true;
  }

 private:
  void print_line(uint32_t frame, double t, const mrt::fuse::WorldFrame& w, const mrt::fuse::MergedFrame& m) {
    nlohmann::json line;
    line["frame"] = frame;
    line["t_capture"] = t;
    line["units"] = "mm";
    nlohmann::json cams = nlohmann::json::array();
    for (const auto& c : w.cameras) cams.push_back({{"camera", c.camera_id}, {"frame", c.frame_number}});
    line["cameras"] = cams;
    line["merged"] = m.merged;
    nlohmann::json robots = nlohmann::json::array();
    for (const auto& p : m.robots) {
      robots.push_back({{"id", p.id}, {"color", color_name(p.color)}, {"x", number(p.x, 0.01)},
                        {"y", number(p.y, 0.01)}, {"heading", number(p.heading, 1e-4)},
                        {"confidence", number(p.confidence, 1e-3)}});
    }
    line["robots"] = robots;
    nlohmann::json tracks = nlohmann::json::array();
    for (const auto& k : tracks_) {
      tracks.push_back({{"track", k.track}, {"id", k.id}, {"color", color_name(k.color)}, {"x", number(k.x, 0.01)},
                        {"y", number(k.y, 0.01)}, {"heading", number(k.heading, 1e-4)}, {"vx", number(k.vx, 0.1)},
                        {"vy", number(k.vy, 0.1)}, {"omega", number(k.omega, 1e-3)},
                        {"visibility", number(k.visibility, 1e-3)}, {"confirmed", k.confirmed != 0}});
    }
    line["tracks"] = tracks;
    std::printf("%s\n", line.dump().c_str());
    std::fflush(stdout);
  }

  const mrt::fuse::FuseOptions& opt_;
  mrt_filter* filter_;
  mrt::publish::SslPublisher* pub_;
  std::string uuid_;
  std::vector<mrt_track> tracks_;
  bool started_ = false;
  double last_t_ = 0;
};

double now_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char** argv) {
  mrt::fuse::FuseOptions opt;
  std::string error;
  const mrt::tools::ParseOutcome outcome =
      mrt::fuse::parse_fuse_options(std::vector<std::string>(argv + 1, argv + argc), opt, error);
  if (auto status = mrt::tools::exit_before_run(outcome, "mrt-fuse", mrt::fuse::fuse_help_text, error)) return *status;
  mrt_filter* filter = nullptr;
  if (mrt_filter_create(&opt.filter, &filter) != MRT_SUCCESS) {
    std::fprintf(stderr, "mrt-fuse: error: %s\n", mrt_last_error());
    return 2;
  }
  mrt::fuse::DetectionReceiver rx;
  if (!rx.open(opt.listen, opt.interface_addr, error)) {
    std::fprintf(stderr, "mrt-fuse: error: %s\n", error.c_str());
    mrt_filter_destroy(filter);
    return 1;
  }
  mrt::publish::SslPublisher pub;
  if (opt.publish_tracked && !pub.open(opt.tracked, error)) {
    std::fprintf(stderr, "mrt-fuse: error: %s\n", error.c_str());
    mrt_filter_destroy(filter);
    return 1;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::fprintf(stderr, "mrt-fuse: listening on %s:%u\n", opt.listen.address.c_str(), rx.port());

  mrt::fuse::WorldFrameAssembler assembler(opt.match_tolerance_ms * 1e-3, static_cast<size_t>(opt.cameras));
  Fuser fuser(opt, filter, opt.publish_tracked ? &pub : nullptr);
  Tally tally;
  const double start = now_s();
  double last_packet = start;
  bool open_frame = false;
  int rc = 0;
  std::vector<uint8_t> bytes;
  while (!g_stop && rc == 0) {
    const double now = now_s();
    if (opt.duration_s > 0 && now - start >= opt.duration_s) break;
    if (opt.idle_exit_s > 0 && now - last_packet >= opt.idle_exit_s) break;
    if (!rx.receive(bytes, 0.02, error)) {
      if (!error.empty()) {
        std::fprintf(stderr, "mrt-fuse: error: %s\n", error.c_str());
        rc = 1;
        break;
      }
      // Quiet for two tolerances: the open instant has all it will get.
      if (open_frame && now_s() - last_packet > 2 * assembler.tolerance_s()) {
        if (auto w = assembler.flush()) {
          if (!fuser.process(*w, tally, error)) rc = 1;
        }
        open_frame = false;
      }
      continue;
    }
    last_packet = now_s();
    ++tally.packets;
    auto frame = mrt::fuse::decode_detection(bytes.data(), bytes.size(), error);
    if (!frame) {
      if (!error.empty()) ++tally.bad_packets;
      continue;
    }
    ++tally.camera_frames;
    tally.cameras.insert(frame->camera_id);
    for (const auto& w : assembler.add(std::move(*frame))) {
      if (!fuser.process(w, tally, error)) rc = 1;
    }
    open_frame = true;
  }
  if (rc == 0) {
    if (auto w = assembler.flush()) {
      if (!fuser.process(*w, tally, error)) rc = 1;
    }
  }
  if (rc != 0) std::fprintf(stderr, "mrt-fuse: error: %s\n", error.c_str());
  std::string cams;
  for (uint32_t c : tally.cameras) cams += (cams.empty() ? "" : ",") + std::to_string(c);
  std::fprintf(stderr,
               "mrt-fuse: %llu packets (%llu not SSL-Vision), %llu camera frames from cameras [%s], "
               "%llu world frames, %llu late frames dropped, %llu duplicate detections merged, "
               "match tolerance %.2f ms\n",
               static_cast<unsigned long long>(tally.packets), static_cast<unsigned long long>(tally.bad_packets),
               static_cast<unsigned long long>(tally.camera_frames), cams.c_str(),
               static_cast<unsigned long long>(tally.world_frames),
               static_cast<unsigned long long>(assembler.late_frames()),
               static_cast<unsigned long long>(tally.merged), assembler.tolerance_s() * 1e3);
  mrt_filter_destroy(filter);
  return rc;
}

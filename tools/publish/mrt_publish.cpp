// mrt-publish: pose JSON lines (mrt-replay's output) on stdin -> SSL-Vision
// packets, so a replayed session reaches RoboCup clients without mrt-replay
// having to know about networks.
#include <sys/time.h>
#include <time.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mrt_publish_options.hpp"
#include "tool_exit.hpp"

namespace {

double now_s() {
  timeval tv{};
  ::gettimeofday(&tv, nullptr);
  return static_cast<double>(tv.tv_sec) + tv.tv_usec * 1e-6;
}

// One pose line -> a detection frame; false (with why) for a line that is
// not one.
bool parse_line(const std::string& line, mrt::publish::DetectionFrame& out, std::string& error) {
  nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("frame") || !j.contains("robots") ||
      !j["frame"].is_number_unsigned() || !j["robots"].is_array()) {
    error = "not a pose line (needs \"frame\" and \"robots\")";
    return false;
  }
  out.frame_number = j["frame"].get<uint32_t>();
  out.robots.clear();
  for (const auto& r : j["robots"]) {
    if (!r.is_object() || !r.contains("id") || !r.contains("x") || !r.contains("y") ||
        !r["id"].is_number_integer() || !r["x"].is_number() || !r["y"].is_number()) {
      error = "a robot without numeric id, x and y";
      return false;
    }
    mrt_pose p{};
    p.id = r["id"].get<int>();
    p.x = r["x"].get<float>();
    p.y = r["y"].get<float>();
    // null (MARKER.md: the heading was not read) stays unknown: no orientation is sent.
    p.heading = r.contains("heading") && r["heading"].is_number() ? r["heading"].get<float>() : NAN;
    p.confidence =
        r.contains("confidence") && r["confidence"].is_number() ? r["confidence"].get<float>() : 1;
    p.color = (r.contains("color") && r["color"] == "blue") || p.id >= 64 ? MRT_COLOR_BLUE
                                                                          : MRT_COLOR_RED;
    out.robots.push_back(p);
  }
  return true;
}

// Sleeps until `t` on the gettimeofday clock (now_s()).
void sleep_until(double t) {
  const double wait = t - now_s();
  if (wait <= 0) return;
  timespec ts{static_cast<time_t>(wait), static_cast<long>((wait - static_cast<double>(static_cast<time_t>(wait))) * 1e9)};
  while (::nanosleep(&ts, &ts) != 0) {
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace mrt::publish;
  MrtPublishOptions options;
  std::string error;
  const mrt::tools::ParseOutcome outcome =
      parse_mrt_publish_options(std::vector<std::string>(argv + 1, argv + argc), options, error);
  if (auto status = mrt::tools::exit_before_run(outcome, "mrt-publish", mrt_publish_help_text, error)) return *status;
  // --pace FPS: one line every 1/FPS s, as a recording's frames came from
  // the cameras (another host's mrt-fuse then sees a live rate), each with the
  // capture time it is due at (not the time the send got the CPU: a capture
  // timestamp is the camera's, not the sender's). --start-at T: the first
  // line's capture time, so that several hosts' replays keep one clock.
  const PublishOptions& opt = options.publish;
  const double pace_fps = options.pace_fps, start_at = options.start_at;
  SslPublisher pub;
  if (!pub.open(opt.target.value_or(PublishTarget{}), error)) {
    std::fprintf(stderr, "mrt-publish: error: %s\n", error.c_str());
    return 1;
  }
  DetectionFrame frame;
  frame.camera_id = opt.camera_id;
  size_t line_no = 0, sent_lines = 0;
  const double start = start_at > 0 ? start_at : now_s();
  for (std::string line; std::getline(std::cin, line);) {
    ++line_no;
    if (line.empty()) continue;
    if (!parse_line(line, frame, error)) {
      std::fprintf(stderr, "mrt-publish: error: stdin line %zu: %s\n", line_no, error.c_str());
      return 1;
    }
    if (pace_fps > 0) {
      frame.t_capture = start + static_cast<double>(sent_lines) / pace_fps;
      sleep_until(frame.t_capture);
    } else {
      frame.t_capture = now_s();
    }
    ++sent_lines;
    if (!pub.send(frame, opt.mapping, error)) {
      std::fprintf(stderr, "mrt-publish: error: %s\n", error.c_str());
      return 1;
    }
  }
  std::fprintf(stderr, "mrt-publish: %llu packets sent\n",
               static_cast<unsigned long long>(pub.packets_sent()));
  return 0;
}

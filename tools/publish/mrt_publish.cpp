// mrt-publish: pose JSON lines (mrt-replay's output) on stdin -> SSL-Vision
// packets, so a replayed session reaches RoboCup clients without mrt-replay
// having to know about networks.
#include <sys/time.h>
#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "publish_options.hpp"

namespace {

const char* kUsage =
    "Usage: mrt-replay [options] INPUT | mrt-publish [options]\n"
    "Reads pose JSON lines (shared/MARKER.md, as mrt-replay and mrt-live print\n"
    "them) on stdin and sends each line's robots as one SSL-Vision packet.\n"
    "t_capture is the time the line was read; frame_number is the line's \"frame\".\n"
    "\n";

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
    p.heading = r.contains("heading") && r["heading"].is_number() ? r["heading"].get<float>() : 0;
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

// --pace FPS: one line every 1/FPS s, as a recording's frames came from
// the cameras (another host's mrt-fuse then sees a live rate), each with the
// capture time it is due at (not the time the send got the CPU: a capture
// timestamp is the camera's, not the sender's). --start-at T: the first
// line's capture time, so that several hosts' replays keep one clock.
constexpr const char* kPaceOption = "--pace";
constexpr const char* kStartAtOption = "--start-at";

}  // namespace

int main(int argc, char** argv) {
  using namespace mrt::publish;
  PublishOptions opt;
  double pace_fps = 0, start_at = 0;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i], value;
    if (arg == kPaceOption || arg == kStartAtOption) {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "mrt-publish: error: %s needs a value\n", arg.c_str());
        return 2;
      }
      value = argv[++i];
      char* end = nullptr;
      const double v = std::strtod(value.c_str(), &end);
      const bool pace = arg == kPaceOption;
      const bool ok = !value.empty() && *end == '\0' && (pace ? v >= 0.01 && v <= 10000 : v > 0 && v < 1e11);
      if (!ok) {
        std::fprintf(stderr, "mrt-publish: error: %s '%s': expects %s\n", arg.c_str(), value.c_str(),
                     pace ? "frames per second in 0.01..10000" : "a unix time in seconds");
        return 2;
      }
      (pace ? pace_fps : start_at) = v;
      continue;
    }
    if (arg == "-h" || arg == "--help") {
      std::printf("%sOptions:\n%s  --pace FPS            send one line every 1/FPS s (a recording at its camera\n"
                  "                        rate), t_capture the time each is due, instead of as\n"
                  "                        fast as they come with t_capture the time read\n"
                  "  --start-at T          with --pace: the first line's time, unix seconds [now]\n"
                  "  --help\n",
                  kUsage, publish_help_text().c_str());
      std::printf("\nWithout --publish-origin, field (0, 0) is pixel 1024,1024 (the centre of\n"
                  "the 2048 x 2048 arena of shared/MARKER.md). Exit status: 0 at the end of\n"
                  "the input, 1 on a bad line or a send failure, 2 on a bad command line.\n");
      return 0;
    }
    if (size_t eq = arg.find('='); eq != std::string::npos) {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
    } else if (is_publish_option(arg)) {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "mrt-publish: error: %s needs a value\n", arg.c_str());
        return 2;
      }
      value = argv[++i];
    }
    if (!is_publish_option(arg)) {
      std::fprintf(stderr, "mrt-publish: error: unknown option '%s' (see mrt-publish --help)\n",
                   arg.c_str());
      return 2;
    }
    std::string why = apply_publish_option(arg, value, opt);
    if (!why.empty()) {
      std::fprintf(stderr, "mrt-publish: error: %s '%s': %s\n", arg.c_str(), value.c_str(),
                   why.c_str());
      return 2;
    }
  }
  SslPublisher pub;
  std::string error;
  if (!pub.open(opt.target.value_or(PublishTarget{}), error)) {
    std::fprintf(stderr, "mrt-publish: error: %s\n", error.c_str());
    return 1;
  }
  DetectionFrame frame;
  frame.camera_id = opt.camera_id;
  size_t line_no = 0, sent_lines = 0;
  if (start_at > 0 && pace_fps == 0) {
    std::fprintf(stderr, "mrt-publish: error: --start-at needs --pace\n");
    return 2;
  }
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

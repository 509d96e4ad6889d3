#include "live_options.hpp"

#include <cctype>
#include <cstdio>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "option_table.hpp"
#include "replay_options.hpp"
#include "strict_number.hpp"

namespace mrt::live {
namespace {

using mrt::tools::parse_float;
using mrt::tools::parse_int;

// Tracker options mean exactly what they mean to mrt-replay, so they are
// handed to its parser rather than parsed a second time here.
const std::map<std::string, bool>& tracker_options() {
  static const std::map<std::string, bool> t = {
      {"--radius", true},   {"--radius-min", true}, {"--radius-max", true},
      {"--bayer", true},    {"--colors", true},     {"--detector", true},
      {"--votes", true},    {"--threads", true},    {"--sobel-threshold", true},
      {"--device", true},   {"--no-downscale", false}, {"--repeated-ids", false}};
  return t;
}

using Handler = mrt::tools::OptionHandler<LiveOptions>;
using OptionSpec = mrt::tools::OptionSpec<LiveOptions>;
using mrt::tools::flag_option;
using mrt::tools::text_option;

Handler int_option(long lo, long hi, int CameraSettings::*field, const char* what) {
  return [=](const std::string& v, LiveOptions& o) -> std::string {
    long n;
    if (!parse_int(v, lo, hi, n)) return std::string("expects ") + what;
    o.camera.*field = static_cast<int>(n);
    return "";
  };
}

std::map<std::string, OptionSpec> option_table() {
  std::map<std::string, OptionSpec> t;
  t["--layout"] = {true, [](const std::string& v, LiveOptions& o) -> std::string {
                     const size_t x = v.find('x');
                     long c, r;
                     if (x == std::string::npos || !parse_int(v.substr(0, x), 1, 8, c) ||
                         !parse_int(v.substr(x + 1), 1, 8, r))
                       return "expects COLUMNSxROWS, 1..8 each (2x2 for four cameras)";
                     o.columns = static_cast<int>(c);
                     o.rows = static_cast<int>(r);
                     o.layout_given = true;
                     return "";
                   }};
  t["--pixel-format"] = {true, [](const std::string& v, LiveOptions& o) -> std::string {
                           mrt_bayer b;
                           if (!bayer_of_pixel_format(v, b))
                             return "expects BayerGR8, BayerRG8, BayerBG8 or BayerGB8";
                           o.camera.pixel_format = v;
                           return "";
                         }};
  t["--width"] = {true, int_option(2, 65536, &CameraSettings::width, "a width in px (even)")};
  t["--height"] = {true, int_option(2, 65536, &CameraSettings::height, "a height in px (even)")};
  t["--x-offset"] = {true, int_option(0, 65536, &CameraSettings::x_offset, "an offset in px")};
  t["--y-offset"] = {true, int_option(0, 65536, &CameraSettings::y_offset, "an offset in px")};
  t["--frequency"] = {true, [](const std::string& v, LiveOptions& o) -> std::string {
                        double f;
                        if (!parse_float(v, 0.1, 10000, f)) return "expects frames/s (0.1..10000)";
                        o.camera.frequency = f;
                        return "";
                      }};
  t["--trigger"] = {true, [](const std::string& v, LiveOptions& o) -> std::string {
                      if (v.empty()) return "expects software, or a hardware line (line1, ...)";
                      std::string lower;
                      for (char ch : v) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
                      if (lower == "software") {
                        o.camera.trigger = CameraSettings::Trigger::kSoftware;
                      } else {
                        o.camera.trigger = CameraSettings::Trigger::kHardware;
                        o.camera.trigger_source = v;  // checked against the camera's sources at open
                      }
                      return "";
                    }};
  t["--exposure"] = {true, [](const std::string& v, LiveOptions& o) -> std::string {
                       double e;
                       if (!parse_float(v, 1, 1e8, e)) return "expects microseconds (>= 1)";
                       o.camera.exposure_us = e;
                       return "";
                     }};
  t["--gain"] = {true, [](const std::string& v, LiveOptions& o) -> std::string {
                   double g;
                   if (!parse_float(v, 0, 1000, g)) return "expects a gain (>= 0)";
                   o.camera.gain = g;
                   return "";
                 }};
  // arv-camera-test's name, and the old one kept as an alias.
  t["--gv-packet-size"] = {true, int_option(576, 65535, &CameraSettings::packet_size,
                                            "bytes per GVSP packet (576..65535)")};
  t["--packet-size"] = t["--gv-packet-size"];
  t["--gv-packet-delay"] = {true, int_option(0, 1000000000, &CameraSettings::packet_delay_ns,
                                             "nanoseconds between packets")};
  t["--gv-socket-buffer-size"] = {
      true, int_option(65536, 1 << 30, &CameraSettings::socket_buffer_bytes,
                       "bytes (65536..1073741824)")};
  t["--no-packet-resend"] = {false, [](const std::string&, LiveOptions& o) -> std::string {
                               o.camera.packet_resend = false;  // arv-camera-test's name
                               return "";
                             }};
  t["--gv-packet-resend"] = {true, [](const std::string& v, LiveOptions& o) -> std::string {
                               if (v == "always")
                                 o.camera.packet_resend = true;
                               else if (v == "never")
                                 o.camera.packet_resend = false;
                               else
                                 return "expects 'always' or 'never'";
                               return "";
                             }};
  t["--buffers"] = {true, int_option(4, 1024, &CameraSettings::buffers, "a count in 4..1024")};
  t["--tolerance"] = {true, [](const std::string& v, LiveOptions& o) -> std::string {
                        double ms;
                        if (!parse_float(v, 0, 10000, ms)) return "expects milliseconds";
                        o.tolerance_ms = ms;
                        return "";
                      }};
  t["--match-clock"] = {true, [](const std::string& v, LiveOptions& o) -> std::string {
                          if (v == "auto")
                            o.match_clock = LiveOptions::MatchClock::kAuto;
                          else if (v == "host")
                            o.match_clock = LiveOptions::MatchClock::kHost;
                          else if (v == "camera")
                            o.match_clock = LiveOptions::MatchClock::kCamera;
                          else
                            return "expects 'auto', 'host' or 'camera'";
                          return "";
                        }};
  t["--lost-after"] = {true, [](const std::string& v, LiveOptions& o) -> std::string {
                         double s;
                         if (!parse_float(v, 0.1, 3600, s)) return "expects seconds (0.1..3600)";
                         o.lost_after_s = s;
                         return "";
                       }};
  t["--duration"] = {true, [](const std::string& v, LiveOptions& o) -> std::string {
                       double s;
                       if (!parse_float(v, 0.1, 1e7, s)) return "expects seconds (> 0)";
                       o.duration_s = s;
                       return "";
                     }};
  t["--record"] = text_option(&LiveOptions::record_dir, "a folder");
  t["--calibration"] = text_option(&LiveOptions::calibration, "a rig file (docs/calibration.md)");
  t["--output"] = text_option(&LiveOptions::output, "a file name");
  t["--quiet"] = flag_option(&LiveOptions::quiet);
  t["--track"] = flag_option(&LiveOptions::track);
  return t;
}

}  // namespace

bool bayer_of_pixel_format(const std::string& f, mrt_bayer& out) {
  static const std::map<std::string, mrt_bayer> m = {{"BayerGR8", MRT_BAYER_GRBG},
                                                     {"BayerRG8", MRT_BAYER_RGGB},
                                                     {"BayerBG8", MRT_BAYER_BGGR},
                                                     {"BayerGB8", MRT_BAYER_GBRG}};
  auto it = m.find(f);
  if (it == m.end()) return false;
  out = it->second;
  return true;
}

ParseResult parse_live_options(const std::vector<std::string>& args) {
  ParseResult r;
  mrt_filter_params_default(&r.options.filter);
  auto fail = [&](const std::string& why) {
    r.outcome = ParseOutcome::kError;
    r.error = why;
    return r;
  };
  const auto table = option_table();
  std::vector<std::string> tracker_args;
  bool bayer_given = false, options_done = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (options_done || arg.size() < 2 || arg[0] != '-') {
      r.options.cameras.push_back(arg);
      continue;
    }
    if (arg == "--") {
      options_done = true;
      continue;
    }
    if (arg == "--help" || arg == "-h") {  // as the other mrt tools take it
      r.outcome = ParseOutcome::kHelp;
      return r;
    }
    if (arg == "--version") {
      r.outcome = ParseOutcome::kVersion;
      return r;
    }
    std::string name = arg, value;
    bool inline_value = false;
    if (size_t eq = arg.find('='); eq != std::string::npos) {
      name = arg.substr(0, eq);
      value = arg.substr(eq + 1);
      inline_value = true;
    }
    bool takes_value;
    auto own = table.find(name);
    auto tracker = tracker_options().find(name);
#if MRT_LIVE_PUBLISH
    const bool publish = mrt::publish::is_publish_option(name);
#else
    const bool publish = false;
    if (name.rfind("--publish", 0) == 0)
      return fail(name + ": this mrt-live was built without protobuf-c (no publishing)");
#endif
    if (own != table.end())
      takes_value = own->second.takes_value;
    else if (tracker != tracker_options().end())
      takes_value = tracker->second;
    else if (publish)
      takes_value = true;
    else
      return fail("unknown option '" + name + "'");
    if (takes_value && !inline_value) {
      if (i + 1 >= args.size()) return fail(name + " needs a value");
      value = args[++i];
    } else if (!takes_value && inline_value) {
      return fail(name + " takes no value");
    }
    std::string why;
    if (own != table.end()) {
      why = own->second.handle(value, r.options);
    } else if (tracker != tracker_options().end()) {
      tracker_args.push_back(name);
      if (takes_value) tracker_args.push_back(value);
      bayer_given = bayer_given || name == "--bayer";
    }
#if MRT_LIVE_PUBLISH
    // An empty target would otherwise quietly mean the multicast default.
    if (publish && value.empty()) why = "expects ADDRESS[:PORT] or :PORT, not an empty text";
#endif
    if (why.empty() && own == table.end() && tracker == tracker_options().end()) {
#if MRT_LIVE_PUBLISH
      why = mrt::publish::apply_publish_option(name, value, r.options.publish);
#endif
    }
    if (!why.empty()) return fail(name + " '" + value + "': " + why);
  }
  // The replay parser wants an input; the name is never opened.
  tracker_args.push_back("--");
  tracker_args.push_back("live");
  mrt::replay::ParseResult tracker = mrt::replay::parse_replay_options(tracker_args);
  if (tracker.outcome != mrt::replay::ParseOutcome::kRun) return fail(tracker.error);
  r.options.params = tracker.options.params;
  r.options.device = tracker.options.device;
  if (!bayer_given) bayer_of_pixel_format(r.options.camera.pixel_format, r.options.params.bayer);

  LiveOptions& o = r.options;
  if (o.cameras.empty()) return fail("no CAMERA given");
  std::set<std::string> seen;
  for (const auto& c : o.cameras)
    if (!seen.insert(c).second) return fail("camera '" + c + "' given twice");
  if (!o.layout_given && o.cameras.size() == 1) o.columns = o.rows = 1;
  if (static_cast<size_t>(o.columns * o.rows) != o.cameras.size())
    return fail("--layout " + std::to_string(o.columns) + "x" + std::to_string(o.rows) +
                " needs " + std::to_string(o.columns * o.rows) + " cameras, got " +
                std::to_string(o.cameras.size()));
  if ((o.camera.width % 2) || (o.camera.height % 2))
    return fail("--width and --height must be even (whole Bayer cells)");
  if ((o.camera.x_offset % 2) || (o.camera.y_offset % 2))
    return fail("--x-offset and --y-offset must be even, or the Bayer pattern shifts");
  if (o.camera.trigger == CameraSettings::Trigger::kHardware && o.camera.frequency > 0)
    return fail("--frequency and --trigger " + o.camera.trigger_source +
                " exclude each other (the line's pulses set the rate)");
  if (o.camera.trigger == CameraSettings::Trigger::kSoftware && o.camera.frequency <= 0)
    return fail("--trigger software needs --frequency (how many triggers a second mrt-live sends)");
#if MRT_LIVE_PUBLISH
  if (o.publish.tracked_target && !o.track) return fail("--publish-tracked needs --track (it sends the tracks)");
#endif
  r.outcome = ParseOutcome::kRun;
  return r;
}

std::string live_help_text() {
  mrt_params d;
  mrt_params_default(&d);
  char radius[32];
  std::snprintf(radius, sizeof radius, "%g", static_cast<double>(d.radius_px));
  std::ostringstream h;
  h << "Usage: mrt-live [options] CAMERA...\n"
       "Tracks robots live from GigE Vision cameras and prints one JSON line of poses\n"
       "per arena frame (shared/MARKER.md), with the camera frames it was made from.\n"
       "\n"
       "CAMERA is an IP address (192.168.10.11), a serial number or an aravis device\n"
       "ID (as arv-tool-0.8 lists them). Four cameras tile the arena 2 x 2: camera 0\n"
       "top-left, 1 top-right, 2 bottom-left, 3 bottom-right. Example:\n"
       "  mrt-live --trigger software --frequency 30 --record /data/run1 \\\n"
       "           192.168.10.11 192.168.10.12 192.168.10.13 192.168.10.14\n"
       "\n"
       "Cameras (names as in arv-camera-test; defaults leave the camera's setting).\n"
       "Every value is checked against the range the camera reports before it streams:\n"
       "  --layout CxR          C columns by R rows of cameras, row by row [2x2; 1x1\n"
       "                        for one camera]\n"
       "  --pixel-format F      BayerGR8, BayerRG8, BayerBG8 or BayerGB8 [BayerGR8]\n"
       "  --width W, --height H region size in px, even [the sensor's maximum]\n"
       "  --x-offset X, --y-offset Y  region offset in px, even [0]\n"
       "  --frequency F         frame rate in frames/s, free running or of the software\n"
       "                        trigger [camera's]\n"
       "  --trigger software    mrt-live fires every camera's software trigger at once,\n"
       "                        --frequency times a second: frames taken together\n"
       "  --trigger LINE        one frame per pulse on a hardware line (line1, ...; the\n"
       "                        camera's names, any case) [free running]\n"
       "  --exposure US         exposure time in microseconds [camera's]\n"
       "  --gain G              gain [camera's]\n"
       "  --gv-packet-size B    GVSP packet size in bytes; 8192 or more needs jumbo\n"
       "                        frames on the NIC [the largest that gets through: found\n"
       "                        with test packets, or the camera's largest within the\n"
       "                        link's MTU] (--packet-size: the same)\n"
       "  --gv-packet-delay NS  inter-packet delay in ns, to spread four cameras'\n"
       "                        bursts on one link [camera's]\n"
       "  --gv-socket-buffer-size B  receive socket buffer per camera; capped by\n"
       "                        net.core.rmem_max [aravis' automatic size]\n"
       "  --no-packet-resend    do not ask for lost packets again [they are asked for]\n"
       "                        (--gv-packet-resend always|never: the same)\n"
       "  --buffers N           aravis buffers per camera stream [16]\n"
       "\n"
       "Frames and cameras:\n"
       "  --tolerance MS        the newest frame of every camera joins one arena frame\n"
       "                        when their timestamps are within MS [0.6 x the frame\n"
       "                        period the cameras are measured to reach; 15 before]\n"
       "  --match-clock auto|host|camera  timestamps to match: host arrival time, or\n"
       "                        the cameras' own clocks; auto: the cameras' when every\n"
       "                        one offers IEEE 1588 (PTP, then enabled) [auto]\n"
       "  --lost-after S        a camera silent for S seconds is reported lost, its\n"
       "                        tile goes black and it is reopened until it answers [2];\n"
       "                        one whose newest frame is 10 frame periods (0.25 s) old\n"
       "                        is left out (black tile) until it catches up\n"
       "\n"
       "Tracker (as in mrt-replay):\n"
       "  --radius R            outer ring radius in px, 4..200, or 0: estimated from\n"
       "                        the first frame with rings in it [" << radius << "]\n"
       "  --radius-min PX       smallest ring radius reported, 4..200, 0 = 0.75 x R [0]\n"
       "  --radius-max PX       largest ring radius reported, 4..200, 0 = 1.25 x R [0]\n"
       "  --bayer PATTERN       override the pattern implied by --pixel-format\n"
       "  --colors LIST         red, or red,blue\n"
       "  --detector NAME       csw or cht\n"
       "  --votes N, --sobel-threshold N, --threads N, --no-downscale, --repeated-ids\n"
       "  --device SPEC         OpenCL device: cpu, gpu, pocl, N[:M], a name part, or a\n"
       "                        program binary named by a path with a '/' (./k.bin)\n"
       "                        or binary:FILE [$MRT_DEVICE, else the first GPU]\n"
       "\n"
       "Output:\n"
       "  --output FILE         poses to FILE instead of stdout\n"
       "  --record DIR          write the tracked frames: DIR/camN/NNNNNN.pgm raw tiles and\n"
       "                        DIR/frames.jsonl (camera frame IDs, timestamps); replay\n"
       "                        with mrt-replay --tiles DIR/cam0 ... DIR/cam3\n"
       "  --calibration RIG     the CAMERAs are the rig file's cameras, in its order, each\n"
       "                        tracked as its own view (their image sizes as the rig\n"
       "                        says): poses gain \"field\" and \"camera\" (MARKER.md),\n"
       "                        --track tracks on the field in mm, --publish sends one\n"
       "                        packet per camera at field poses and the rig's geometry\n"
#if MRT_LIVE_PUBLISH
    << mrt::publish::publish_help_text()
#endif
    << "  --duration S          stop after S seconds [until Ctrl-C]\n"
       "  --quiet               no status line each second (the summary stays)\n"
       "  --track               also filter the poses over time (the library's\n"
       "                        mrt_filter, at each frame's capture time): a \"tracks\"\n"
       "                        array per line, as mrt-replay --track gives\n"
       "  -h, --help, --version\n"
       "\n"
       "A status line goes to stderr each second: per camera frames/s, completed and\n"
       "dropped frames, missing and resent packets, frames in no arena frame (busy:\n"
       "the tracker was still on the last one; unpaired: no frame of every other\n"
       "camera within the tolerance); tracker frames/s, latency (camera frame arrival\n"
       "to poses written) and the tolerance. Ctrl-C or --duration ends with a summary\n"
       "of the counters (rates over the session clock).\n"
       "\n"
       "Exit status: 0 after a clean stop, 1 when a camera cannot be opened or set up\n"
       "at start or tracking fails, 2 on a bad command line.\n";
  return h.str();
}

}  // namespace mrt::live

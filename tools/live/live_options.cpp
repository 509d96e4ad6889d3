#include "live_options.hpp"

#include <cctype>
#include <map>
#include <set>

#include "option_help.hpp"
#include "strict_number.hpp"
#include "tracker_options.hpp"
#if MRT_LIVE_PUBLISH
#include "publish_option_list.hpp"
#endif

namespace mrt::live {
namespace {

using mrt::tools::integer_in;
using mrt::tools::part_option;
using mrt::tools::NumberRange;
using mrt::tools::OptionList;
using mrt::tools::parse_int;
using mrt::tools::real_in;
using Spec = mrt::tools::OptionSpec<LiveOptions>;

constexpr auto kCamera = &LiveOptions::camera;

mrt::tools::RangedOptionSpec<LiveOptions> layout_spec() {
  const NumberRange cameras_per_side{1, 8};
  const std::string expects = "expects COLUMNSxROWS, " + cameras_per_side.text() + " each (2x2 for four cameras)";
  return {{true,
           [cameras_per_side, expects](const std::string& v, LiveOptions& o) -> std::string {
             const long lo = static_cast<long>(cameras_per_side.lo), hi = static_cast<long>(cameras_per_side.hi);
             const size_t x = v.find('x');
             long c, r;
             if (x == std::string::npos || !parse_int(v.substr(0, x), lo, hi, c) || !parse_int(v.substr(x + 1), lo, hi, r))
               return expects;
             o.columns = static_cast<int>(c);
             o.rows = static_cast<int>(r);
             o.layout_given = true;
             return "";
           }},
          cameras_per_side.text()};
}

mrt::tools::OptionSpec<CameraSettings> pixel_format_spec() {
  return {true, [](const std::string& v, CameraSettings& c) -> std::string {
            mrt_bayer b;
            if (!bayer_of_pixel_format(v, b)) return "expects BayerGR8, BayerRG8, BayerBG8 or BayerGB8";
            c.pixel_format = v;
            return "";
          }};
}

mrt::tools::OptionSpec<CameraSettings> trigger_spec() {
  return {true, [](const std::string& v, CameraSettings& c) -> std::string {
            if (v.empty()) return "expects software, or a hardware line (line1, ...)";
            std::string lower;
            for (char ch : v) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
            if (lower == "software") {
              c.trigger = CameraSettings::Trigger::kSoftware;
            } else {
              c.trigger = CameraSettings::Trigger::kHardware;
              c.trigger_source = v;  // checked against the camera's sources at open
            }
            return "";
          }};
}

// The camera settings, named as arv-camera-test names them where it has
// the setting; every value is checked again against the camera's own
// ranges at open (camera_limits).
void add_camera_options(OptionList<LiveOptions>& l) {
  using C = CameraSettings;
  l.add("--layout", "CxR", layout_spec(),
        "C columns by R rows of cameras ({range} each), row by\n"
        "row [2x2; 1x1 for one camera]");
  l.add("--pixel-format", "F", part_option(kCamera, pixel_format_spec()),
        "BayerGR8, BayerRG8, BayerBG8 or BayerGB8 [BayerGR8]");
  l.add("--width", "W", part_option(kCamera, integer_in(&C::width, {2, 65536}, "expects a width in px (even), {range}")),
        "region width in px, even, {range} [the sensor's\n"
        "maximum]");
  l.add("--height", "H", part_option(kCamera, integer_in(&C::height, {2, 65536}, "expects a height in px (even), {range}")),
        "region height in px, even, {range} [the sensor's\n"
        "maximum]");
  l.add("--x-offset", "X", part_option(kCamera, integer_in(&C::x_offset, {0, 65536}, "expects an offset in px, {range}")),
        "region offset in px, even, {range} [0]");
  l.add("--y-offset", "Y", part_option(kCamera, integer_in(&C::y_offset, {0, 65536}, "expects an offset in px, {range}")),
        "region offset in px, even, {range} [0]");
  l.add("--frequency", "F", part_option(kCamera, real_in(&C::frequency, {0.1, 10000}, "expects frames/s ({range})")),
        "frame rate in frames/s ({range}), free running or of\n"
        "the software trigger [camera's]");
  l.add("--trigger", "software|LINE", part_option(kCamera, trigger_spec()),
        "software: mrt-live fires every camera's software\n"
        "trigger at once, --frequency times a second: frames\n"
        "taken together; LINE: one frame per pulse on a hardware\n"
        "line (line1, ...; the camera's names, any case) [free\n"
        "running]");
  l.add("--exposure", "US", part_option(kCamera, real_in(&C::exposure_us, {1, 1e8}, "expects microseconds ({range})")),
        "exposure time in microseconds, {range} [camera's]");
  l.add("--gain", "G", part_option(kCamera, real_in(&C::gain, {0, 1000}, "expects a gain ({range})")),
        "gain, {range} [camera's]");
  l.add("--gv-packet-size", "B",
        part_option(kCamera, integer_in(&C::packet_size, {576, 65535}, "expects bytes per GVSP packet ({range})")),
        "GVSP packet size in bytes, {range}; 8192 or more\n"
        "needs jumbo frames on the NIC [the largest that gets\n"
        "through: found with test packets, or the camera's\n"
        "largest within the link's MTU]",
        {"--packet-size"});
  l.add("--gv-packet-delay", "NS",
        part_option(kCamera, integer_in(&C::packet_delay_ns, {0, 1e9}, "expects nanoseconds between packets ({range})")),
        "inter-packet delay in ns ({range}), to spread four\n"
        "cameras' bursts on one link [camera's]");
  l.add("--gv-socket-buffer-size", "B",
        part_option(kCamera, integer_in(&C::socket_buffer_bytes, {65536, 1 << 30}, "expects bytes ({range})")),
        "receive socket buffer per camera,\n"
        "{range}; capped by net.core.rmem_max [aravis'\n"
        "automatic size]");
  l.add_switch("--no-packet-resend", part_option(kCamera, mrt::tools::set_option(&C::packet_resend, false)),
               "do not ask for lost packets again [they are asked for]");
  l.add("--gv-packet-resend", "MODE",
        part_option(kCamera, mrt::tools::choice_option(&C::packet_resend, {{"always", true}, {"never", false}})),
        "{range}; never: as --no-packet-resend [always]");
  l.add("--buffers", "N", part_option(kCamera, integer_in(&C::buffers, {4, 1024}, "expects a count in {range}")),
        "aravis buffers per camera stream, {range} [16]");
}

// How camera frames become arena frames.
void add_matching_options(OptionList<LiveOptions>& l) {
  l.add("--tolerance", "MS", real_in(&LiveOptions::tolerance_ms, {0, 10000}, "expects milliseconds ({range})"),
        "the newest frame of every camera joins one arena frame\n"
        "when their timestamps are within MS ({range})\n"
        "[0.6 x the frame period the cameras are measured to\n"
        "reach; 15 before]");
  l.add("--match-clock", "CLOCK",
        mrt::tools::choice_option(&LiveOptions::match_clock, {{"auto", LiveOptions::MatchClock::kAuto},
                                                              {"host", LiveOptions::MatchClock::kHost},
                                                              {"camera", LiveOptions::MatchClock::kCamera}}),
        "{range}: timestamps to match: host arrival time, or the cameras' own clocks; auto: the "
        "cameras' when every one offers IEEE 1588 (PTP, then enabled) [auto]");
  l.add("--lost-after", "S", real_in(&LiveOptions::lost_after_s, {0.1, 3600}, "expects seconds ({range})"),
        "a camera silent for S seconds ({range}) is reported\n"
        "lost, its tile goes black and it is reopened until it\n"
        "answers [2]; one whose newest frame is 10 frame periods\n"
        "(0.25 s) old is left out (black tile) until it catches\n"
        "up");
}

void add_output_options(OptionList<LiveOptions>& l) {
  using mrt::tools::flag_option;
  using mrt::tools::text_option;
  l.add("--output", "FILE", text_option(&LiveOptions::output, "a file name"), "poses to FILE instead of stdout");
  l.add("--record", "DIR", text_option(&LiveOptions::record_dir, "a folder"),
        "write the tracked frames: DIR/camN/NNNNNN.pgm raw tiles\n"
        "and DIR/frames.jsonl (camera frame IDs, timestamps);\n"
        "replay with mrt-replay --tiles DIR/cam0 ... DIR/cam3");
  l.add("--calibration", "RIG", text_option(&LiveOptions::calibration, "a rig file (docs/calibration.md)"),
        "the CAMERAs are the rig file's cameras, in its order,\n"
        "each tracked as its own view (their image sizes as the\n"
        "rig says): poses gain \"field\" and \"camera\" (MARKER.md),\n"
        "--track tracks on the field in mm, --publish sends one\n"
        "packet per camera at field poses and the rig's geometry");
#if MRT_LIVE_PUBLISH
  mrt::publish::add_publish_options(l, &LiveOptions::publish, /*refuse_empty=*/true);
#endif
  l.add("--duration", "S", real_in(&LiveOptions::duration_s, {0.1, 1e7}, "expects seconds ({range})"),
        "stop after S seconds ({range}) [until Ctrl-C]");
  l.add_switch("--quiet", flag_option(&LiveOptions::quiet), "no status line each second (the summary stays)");
  l.add("--keep-awake", "N", integer_in(&LiveOptions::keep_awake, {0, 1024}, "expects a thread count in {range}"),
        "N idle-priority (SCHED_IDLE) threads spin between\n"
        "frames so that the cores never sleep: a frame on cores\n"
        "that slept takes 1.5-2 x as long. 0: none, the cores\n"
        "idle (less power) ({range}) [one per CPU mrt-live may\n"
        "run on]");
  l.add_switch("--track", flag_option(&LiveOptions::track),
               "also filter the poses over time (the library's\n"
               "mrt_filter, at each frame's capture time): a \"tracks\"\n"
               "array per line, as mrt-replay --track gives");
}

// Every option of mrt-live, in the order --help lists them.
OptionList<LiveOptions> live_option_list() {
  OptionList<LiveOptions> l;
  l.text("Cameras (names as in arv-camera-test; defaults leave the camera's setting).\n"
         "Every value is checked against the range the camera reports before it streams:\n");
  add_camera_options(l);
  l.text("\nFrames and cameras:\n");
  add_matching_options(l);
  l.text("\nTracker (as in mrt-replay; --bayer overrides what --pixel-format implies):\n");
  mrt::tools::add_tracker_options(l, &LiveOptions::tracker);
  l.text("\nOutput:\n");
  add_output_options(l);
  l.text("  -h, --help, --version\n");
  return l;
}

// Checks between options, once all are read. "" when they fit.
std::string combination_error(const LiveOptions& o) {
  if (std::string why = mrt::tools::tracker_options_error(o.tracker); !why.empty()) return why;
  if (o.cameras.empty()) return "no CAMERA given";
  std::set<std::string> seen;
  for (const auto& c : o.cameras)
    if (!seen.insert(c).second) return "camera '" + c + "' given twice";
  if (static_cast<size_t>(o.columns * o.rows) != o.cameras.size())
    return "--layout " + std::to_string(o.columns) + "x" + std::to_string(o.rows) + " needs " +
           std::to_string(o.columns * o.rows) + " cameras, got " + std::to_string(o.cameras.size());
  if ((o.camera.width % 2) || (o.camera.height % 2)) return "--width and --height must be even (whole Bayer cells)";
  if ((o.camera.x_offset % 2) || (o.camera.y_offset % 2))
    return "--x-offset and --y-offset must be even, or the Bayer pattern shifts";
  if (o.camera.trigger == CameraSettings::Trigger::kHardware && o.camera.frequency > 0)
    return "--frequency and --trigger " + o.camera.trigger_source +
           " exclude each other (the line's pulses set the rate)";
  if (o.camera.trigger == CameraSettings::Trigger::kSoftware && o.camera.frequency <= 0)
    return "--trigger software needs --frequency (how many triggers a second mrt-live sends)";
#if MRT_LIVE_PUBLISH
  if (o.publish.tracked_target && !o.track) return "--publish-tracked needs --track (it sends the tracks)";
#endif
  return "";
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
  LiveOptions& o = r.options;
  o.tracker = mrt::tools::default_tracker_options();
  mrt_filter_params_default(&o.filter);
  r.outcome = mrt::tools::parse_with_table(args, live_option_list().table(), o, o.cameras, r.error);
#if !MRT_LIVE_PUBLISH
  // Without protobuf-c the --publish* options are not in the table: say why.
  if (r.outcome == ParseOutcome::kError)
    mrt::tools::explain_missing_family(r.error, "--publish", "this mrt-live was built without protobuf-c (no publishing)");
#endif
  if (r.outcome != ParseOutcome::kRun) return r;
  if (!o.tracker.bayer_given) bayer_of_pixel_format(o.camera.pixel_format, o.tracker.params.bayer);
  if (!o.layout_given && o.cameras.size() == 1) o.columns = o.rows = 1;
  if (std::string why = combination_error(o); !why.empty()) {
    r.outcome = ParseOutcome::kError;
    r.error = why;
  }
  return r;
}

std::string live_help_text() {
  return "Usage: mrt-live [options] CAMERA...\n"
         "Tracks robots live from GigE Vision cameras and prints one JSON line of poses\n"
         "per arena frame (shared/MARKER.md), with the camera frames it was made from.\n"
         "\n"
         "CAMERA is an IP address (192.168.10.11), a serial number or an aravis device\n"
         "ID (as arv-tool-0.8 lists them). Four cameras tile the arena 2 x 2: camera 0\n"
         "top-left, 1 top-right, 2 bottom-left, 3 bottom-right. Example:\n"
         "  mrt-live --trigger software --frequency 30 --record /data/run1 \\\n"
         "           192.168.10.11 192.168.10.12 192.168.10.13 192.168.10.14\n"
         "\n" +
         live_option_list().help_text() +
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
}

}  // namespace mrt::live

#include "replay_options.hpp"

#include <sstream>

#include "option_help.hpp"
#include "strict_number.hpp"
#include "tracker_options.hpp"
#if MRT_REPLAY_PUBLISH
#include "publish_option_list.hpp"
#endif

namespace mrt::replay {
namespace {

using mrt::tools::NumberRange;
using mrt::tools::OptionList;
using mrt::tools::parse_int;
using Spec = mrt::tools::OptionSpec<ReplayOptions>;

bool parse_crop(const std::string& text, CropRect& out) {
  long v[4];
  std::stringstream in(text);
  std::string part;
  for (int i = 0; i < 4; ++i) {
    if (!std::getline(in, part, ',')) return false;
    if (!parse_int(part, i < 2 ? 0 : 1, 1 << 20, v[i])) return false;
  }
  if (std::getline(in, part, ',')) return false;
  out = {static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2]), static_cast<int>(v[3])};
  return true;
}

Spec overlay_crop_spec() {
  return {true, [](const std::string& v, ReplayOptions& o) -> std::string {
            CropRect c;
            if (!parse_crop(v, c)) return "expects X,Y,W,H in pixels (W, H >= 1)";
            o.overlay_crop = c;
            return "";
          }};
}

// Every option of mrt-replay, in the order --help lists them.
OptionList<ReplayOptions> replay_option_list() {
  using mrt::tools::flag_option;
  using mrt::tools::text_option;
  OptionList<ReplayOptions> l;
  l.text("Tracker (defaults from the library):\n");
  mrt::tools::add_tracker_options(l, &ReplayOptions::tracker);
  l.add("--inflight", "K",
        mrt::tools::integer_in(&ReplayOptions::inflight, {1, 8}, "expects a number of frames in {range}"),
        "frames tracked at once ({range}), each on its own tracker\n"
        "and OpenCL queue, so uploads, kernels and decoding of\n"
        "neighbouring frames overlap [2]");
  l.text("\nInput:\n");
  l.add_switch("--tiles", flag_option(&ReplayOptions::tiles),
               "the four INPUTs are cameras 0..3 tiled 2 x 2 (0 top-\n"
               "left, 1 top-right, 2 bottom-left, 3 bottom-right)");
  l.add("--calibration", "RIG", text_option(&ReplayOptions::calibration, "a rig file (docs/calibration.md)"),
        "with --tiles: the INPUTs are the rig file's cameras, in\n"
        "its order (1..16, sizes as the rig says), each tracked\n"
        "as its own view; poses gain \"field\" {x, y mm,\n"
        "heading CCW from +x} and \"camera\" (MARKER.md), robots\n"
        "seen by two cameras reported once; the ring radius\n"
        "comes from the calibration (--radius is not used);\n"
        "--overlay draws each camera's view in a grid; --track\n"
        "tracks on the field (\"field\" {x, y, heading, vx, vy,\n"
        "omega} in mm, mm/s); --publish sends one packet per\n"
        "camera at field poses and the rig's geometry each second");
  l.text("\nOutput:\n");
  l.add("--output", "FILE", text_option(&ReplayOptions::output, "a file name"),
        "poses to FILE instead of stdout (complete only on\n"
        "success)");
  l.add_switch("--csv", flag_option(&ReplayOptions::csv),
               "CSV rows (frame,source,id,x,y,heading,confidence,radius)\n"
               "instead of JSON lines (which also give radius_px and the\n"
               "clusters rejected per reason)");
  l.add("--overlay", "DIR|FILE", text_option(&ReplayOptions::overlay, "a folder or a .mkv/.avi file"),
        "draw the poses on colour frames: PNGs in DIR, or a\n"
        "video if FILE ends in .mkv (FFV1) or .avi (MJPG)");
  l.add("--overlay-crop", "X,Y,W,H", overlay_crop_spec(), "draw only this region of each frame");
  l.add_switch("--explain", flag_option(&ReplayOptions::explain),
               "the overlay also draws every rejected cluster (a cyan\n"
               "circle of its fitted radius, or a cross, and the reason)");
  l.add("--truth", "DIR", text_option(&ReplayOptions::truth_dir, "a folder of NAME.json files"),
        "score against DIR/NAME.json like shared/tools/score.py");
  l.add("--truth-json", "FILE", text_option(&ReplayOptions::truth_json, "a file name"),
        "write the score as one JSON line to FILE");
  l.add_switch("--quiet", flag_option(&ReplayOptions::quiet), "no progress or summary on stderr");
  l.add_switch("--track", flag_option(&ReplayOptions::track),
               "also filter the poses over time (the library's\n"
               "mrt_filter): a \"tracks\" array per line, each with\n"
               "track (a number that stays with its robot), id, x, y,\n"
               "heading, vx, vy (px/s), omega (rad/s), visibility");
  l.add("--fps", "F",
        mrt::tools::real_in(&ReplayOptions::fps, NumberRange{0, 100000, true}, "expects frames per second, {range}"),
        "the frames' rate, {range}, for --track's\n"
        "frame times [30]; an mrt-live recording (DIR/camN with\n"
        "DIR/frames.jsonl) is timed by its capture times instead");
#if MRT_REPLAY_PUBLISH
  mrt::publish::add_publish_options(l, &ReplayOptions::publish, /*refuse_empty=*/false);
#endif
  l.text("  -h, --help, --version\n");
  return l;
}

// Checks between options, once all are read. "" when they fit.
std::string combination_error(const ReplayOptions& o) {
  if (o.inputs.empty()) return "no INPUT given";
  if (!o.calibration.empty() && !o.tiles)
    return "--calibration needs --tiles: one INPUT per camera of the rig, in its order";
  if (!o.calibration.empty() && o.inputs.size() > MRT_MAX_CAMERAS)
    return "--calibration --tiles takes 1.." + std::to_string(MRT_MAX_CAMERAS) + " inputs, got " +
           std::to_string(o.inputs.size());
  if (!o.calibration.empty() && o.explain) return "--explain draws rejections in arena pixels: not with --calibration";
  if (!o.calibration.empty() && !o.truth_dir.empty())
    return "--truth scores arena pixels: score --calibration's field poses with shared/tools/score.py";
  if (o.tiles && o.calibration.empty() && o.inputs.size() != 4)
    return "--tiles needs exactly four inputs (cameras 0..3), got " + std::to_string(o.inputs.size());
  if (o.overlay_crop && o.overlay.empty()) return "--overlay-crop needs --overlay";
  if (o.explain && o.overlay.empty()) return "--explain needs --overlay (it draws there)";
  if (std::string why = mrt::tools::tracker_options_error(o.tracker); !why.empty()) return why;
  if (!o.truth_json.empty() && o.truth_dir.empty()) return "--truth-json needs --truth";
#if MRT_REPLAY_PUBLISH
  if (o.publish.tracked_target && !o.track) return "--publish-tracked needs --track (it sends the tracks)";
#endif
  return "";
}

}  // namespace

ParseResult parse_replay_options(const std::vector<std::string>& args) {
  ParseResult r;
  r.options.tracker = mrt::tools::default_tracker_options();
  mrt_filter_params_default(&r.options.filter);
  r.outcome = mrt::tools::parse_with_table(args, replay_option_list().table(), r.options, r.options.inputs, r.error);
#if !MRT_REPLAY_PUBLISH
  // Without protobuf-c the --publish* options are not in the table: say why.
  if (r.outcome == ParseOutcome::kError)
    mrt::tools::explain_missing_family(r.error, "--publish", "this mrt-replay was built without protobuf-c (no publishing)");
#endif
  if (r.outcome != ParseOutcome::kRun) return r;
  if (std::string why = combination_error(r.options); !why.empty()) {
    r.outcome = ParseOutcome::kError;
    r.error = why;
  }
  return r;
}

std::string replay_help_text() {
  return "Usage: mrt-replay [options] INPUT...\n"
         "Tracks recorded raw Bayer frames offline and prints one JSON line of poses\n"
         "per frame (shared/MARKER.md).\n"
         "\n"
         "INPUT is a folder of .pgm/.png frames (taken in name order), a single image\n"
         "file, or a lossless video of 8-bit mosaics (FFV1 in .mkv). Several INPUTs\n"
         "are replayed one after the other.\n"
         "\n" +
         replay_option_list().help_text() +
         "\n"
         "Robots whose barcode cannot be read have id -1, those without a readable\n"
         "pentagon a null heading. The summary on stderr counts them and the rejected\n"
         "clusters per reason, and when frames came out empty or mostly rejected it\n"
         "names the likely cause (radius, Bayer pattern or colours, focus).\n"
         "\n"
         "Exit status: 0 on success, 1 on bad input or a tracking failure, 2 on a bad\n"
         "command line.\n";
}

}  // namespace mrt::replay

#include "replay_options.hpp"

#include "option_table.hpp"
#include "strict_number.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>

namespace mrt::replay {
namespace {

using mrt::tools::parse_float;
using mrt::tools::parse_int;

bool parse_crop(const std::string& text, CropRect& out) {
  long v[4];
  std::stringstream in(text);
  std::string part;
  for (int i = 0; i < 4; ++i) {
    if (!std::getline(in, part, ',')) return false;
    if (!parse_int(part, i < 2 ? 0 : 1, 1 << 20, v[i])) return false;
  }
  if (std::getline(in, part, ',')) return false;
  out = {static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2]),
         static_cast<int>(v[3])};
  return true;
}

std::string number_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// "4..200": the library's range of radii, never a wider one of our own.
std::string radius_range_text() {
  return number_text(MRT_RADIUS_MIN_PX) + ".." + number_text(MRT_RADIUS_MAX_PX);
}

const char* detector_name(mrt_detector d) { return d == MRT_DETECTOR_CHT ? "cht" : "csw"; }

// An option's handler returns "" when the value is fine, or why it is not.
using OptionSpec = mrt::tools::OptionSpec<ReplayOptions>;
using mrt::tools::flag_option;
using mrt::tools::text_option;

// A radius in px within the library's range, or 0, which means `zero_means`.
OptionSpec radius_option(float mrt_params::*field, const char* zero_means) {
  return {true, [field, zero_means](const std::string& v, ReplayOptions& o) -> std::string {
            double r;
            if (!parse_float(v, 0, MRT_RADIUS_MAX_PX, r) || (r != 0 && r < MRT_RADIUS_MIN_PX))
              return "expects a radius in px (" + radius_range_text() + "), " + zero_means;
            o.params.*field = static_cast<float>(r);
            return "";
          }};
}

// The radius options together, as the library will check them when the
// tracker is made; here a mistake is named by its options and refused
// before any device is opened. "" when they fit.
std::string radius_range_error(const mrt_params& p) {
  const double lo = p.radius_min_px > 0 ? p.radius_min_px : MRT_RADIUS_RANGE_LOW * p.radius_px;
  const double hi = p.radius_max_px > 0 ? p.radius_max_px : MRT_RADIUS_RANGE_HIGH * p.radius_px;
  if (p.radius_min_px > 0 && p.radius_max_px > 0 && lo > hi)
    return "--radius-min " + number_text(lo) + " is above --radius-max " + number_text(hi);
  if (p.radius_px > 0 && (p.radius_px < lo || p.radius_px > hi))
    return "--radius " + number_text(p.radius_px) + " lies outside the radius range " + number_text(lo) +
           ".." + number_text(hi) + " px of --radius-min/--radius-max";
  return "";
}

std::map<std::string, OptionSpec> option_table() {
  std::map<std::string, OptionSpec> t;
  t["--radius"] = radius_option(&mrt_params::radius_px, "or 0 to estimate it from the frames");
  t["--radius-min"] = radius_option(&mrt_params::radius_min_px, "or 0 for 0.75 x --radius");
  t["--radius-max"] = radius_option(&mrt_params::radius_max_px, "or 0 for 1.25 x --radius");
  t["--bayer"] = {true, [](const std::string& v, ReplayOptions& o) -> std::string {
                    if (mrt_bayer_parse(v.c_str(), &o.params.bayer) != MRT_SUCCESS)
                      return "expects GRBG, RGGB, BGGR or GBRG";
                    return "";
                  }};
  t["--colors"] = {true, [](const std::string& v, ReplayOptions& o) -> std::string {
                     if (v == "red")
                       o.params.num_colors = 1;
                     else if (v == "red,blue")
                       o.params.num_colors = 2;
                     else
                       return "expects 'red' or 'red,blue'";
                     return "";
                   }};
  t["--detector"] = {true, [](const std::string& v, ReplayOptions& o) -> std::string {
                       if (v == "csw")
                         o.params.detector = MRT_DETECTOR_CSW;
                       else if (v == "cht")
                         o.params.detector = MRT_DETECTOR_CHT;
                       else
                         return "expects 'csw' or 'cht'";
                       return "";
                     }};
  t["--votes"] = {true, [](const std::string& v, ReplayOptions& o) -> std::string {
                    long n;
                    if (!parse_int(v, 16, 32, n) || (n != 16 && n != 32)) return "expects 16 or 32";
                    o.params.votes = static_cast<int>(n);
                    return "";
                  }};
  t["--no-downscale"] = {false, [](const std::string&, ReplayOptions& o) -> std::string {
                           o.params.downscale = 0;
                           return "";
                         }};
  t["--repeated-ids"] = {false, [](const std::string&, ReplayOptions& o) -> std::string {
                           o.params.unique_ids = 0;
                           return "";
                         }};
  t["--no-white-balance"] = {false, [](const std::string&, ReplayOptions& o) -> std::string {
                               o.params.white_balance = 0;
                               return "";
                             }};
  t["--white-balance-grid"] = {true, [](const std::string& v, ReplayOptions& o) -> std::string {
                                 const std::string range = "1.." + std::to_string(MRT_WHITE_BALANCE_MAX_REGIONS);
                                 const std::string expects = "expects COLSxROWS, each " + range + " (e.g. 2x2)";
                                 const size_t x = v.find('x');
                                 if (x == std::string::npos) return expects;
                                 long cols, rows;
                                 if (!parse_int(v.substr(0, x), 1, MRT_WHITE_BALANCE_MAX_REGIONS, cols) ||
                                     !parse_int(v.substr(x + 1), 1, MRT_WHITE_BALANCE_MAX_REGIONS, rows))
                                   return expects;
                                 o.params.white_balance_cols = static_cast<int>(cols);
                                 o.params.white_balance_rows = static_cast<int>(rows);
                                 return "";
                               }};
  t["--device"] = {true, [](const std::string& v, ReplayOptions& o) -> std::string {
                     o.device = v;
                     return "";
                   }};
  t["--sobel-threshold"] = {true, [](const std::string& v, ReplayOptions& o) -> std::string {
                              long n;
                              if (!parse_int(v, 1, 255, n)) return "expects a number in 1..255";
                              o.params.sobel_threshold = static_cast<int>(n);
                              return "";
                            }};
  t["--threads"] = {true, [](const std::string& v, ReplayOptions& o) -> std::string {
                      long n;
                      if (!parse_int(v, 0, 256, n))
                        return "expects a number in 0..256 (0 = all cores)";
                      o.params.decode_threads = static_cast<int>(n);
                      return "";
                    }};
  t["--inflight"] = {true, [](const std::string& v, ReplayOptions& o) -> std::string {
                       long n;
                       if (!parse_int(v, 1, 8, n)) return "expects a number of frames in 1..8";
                       o.inflight = static_cast<int>(n);
                       return "";
                     }};
  t["--tiles"] = flag_option(&ReplayOptions::tiles);
  t["--calibration"] = text_option(&ReplayOptions::calibration, "a rig file (docs/calibration.md)");
  t["--output"] = text_option(&ReplayOptions::output, "a file name");
  t["--csv"] = flag_option(&ReplayOptions::csv);
  t["--overlay"] = text_option(&ReplayOptions::overlay, "a folder or a .mkv/.avi file");
  t["--overlay-crop"] = {true, [](const std::string& v, ReplayOptions& o) -> std::string {
                           CropRect c;
                           if (!parse_crop(v, c)) return "expects X,Y,W,H in pixels (W, H >= 1)";
                           o.overlay_crop = c;
                           return "";
                         }};
  t["--truth"] = text_option(&ReplayOptions::truth_dir, "a folder of NAME.json files");
  t["--truth-json"] = text_option(&ReplayOptions::truth_json, "a file name");
  t["--explain"] = flag_option(&ReplayOptions::explain);
  t["--quiet"] = flag_option(&ReplayOptions::quiet);
  t["--track"] = flag_option(&ReplayOptions::track);
  t["--fps"] = {true, [](const std::string& v, ReplayOptions& o) -> std::string {
                  double fps;
                  if (!parse_float(v, 0, 100000, fps) || fps <= 0) return "expects frames per second, > 0 and <= 100000";
                  o.fps = fps;
                  return "";
                }};
  return t;
}

}  // namespace

ParseResult parse_replay_options(const std::vector<std::string>& args) {
  ParseResult r;
  mrt_params_default(&r.options.params);
  mrt_filter_params_default(&r.options.filter);
  auto fail = [&](const std::string& why) {
    r.outcome = ParseOutcome::kError;
    r.error = why;
    return r;
  };
  const auto table = option_table();
  bool options_done = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (options_done || arg.size() < 2 || arg[0] != '-') {
      r.options.inputs.push_back(arg);
      continue;
    }
    if (arg == "--") {
      options_done = true;
      continue;
    }
    if (arg == "-h" || arg == "--help") {
      r.outcome = ParseOutcome::kHelp;
      return r;
    }
    if (arg == "--version") {
      r.outcome = ParseOutcome::kVersion;
      return r;
    }
    std::string name = arg, value;
    bool inline_value = false;
    if (size_t eq = arg.find('='); eq != std::string::npos && arg.rfind("--", 0) == 0) {
      name = arg.substr(0, eq);
      value = arg.substr(eq + 1);
      inline_value = true;
    }
#if MRT_REPLAY_PUBLISH
    if (publish::is_publish_option(name)) {
      if (!inline_value) {
        if (i + 1 >= args.size()) return fail(name + " needs a value");
        value = args[++i];
      }
      std::string why = publish::apply_publish_option(name, value, r.options.publish);
      if (!why.empty()) return fail(name + " '" + value + "': " + why);
      continue;
    }
#else
    if (name.rfind("--publish", 0) == 0)
      return fail(name + ": this mrt-replay was built without protobuf-c (no publishing)");
#endif
    auto it = table.find(name);
    if (it == table.end()) return fail("unknown option '" + name + "'");
    if (it->second.takes_value && !inline_value) {
      if (i + 1 >= args.size()) return fail(name + " needs a value");
      value = args[++i];
    } else if (!it->second.takes_value && inline_value) {
      return fail(name + " takes no value");
    }
    std::string why = it->second.handle(value, r.options);
    if (!why.empty()) return fail(name + " '" + value + "': " + why);
  }
  const ReplayOptions& o = r.options;
  if (o.inputs.empty()) return fail("no INPUT given");
  if (!o.calibration.empty() && !o.tiles)
    return fail("--calibration needs --tiles: one INPUT per camera of the rig, in its order");
  if (!o.calibration.empty() && o.inputs.size() > MRT_MAX_CAMERAS)
    return fail("--calibration --tiles takes 1.." + std::to_string(MRT_MAX_CAMERAS) + " inputs, got " +
                std::to_string(o.inputs.size()));
  if (!o.calibration.empty() && o.explain)
    return fail("--explain draws rejections in arena pixels: not with --calibration");
  if (!o.calibration.empty() && !o.truth_dir.empty())
    return fail("--truth scores arena pixels: score --calibration's field poses with shared/tools/score.py");
  if (o.tiles && o.calibration.empty() && o.inputs.size() != 4)
    return fail("--tiles needs exactly four inputs (cameras 0..3), got " +
                std::to_string(o.inputs.size()));
  if (o.overlay_crop && o.overlay.empty()) return fail("--overlay-crop needs --overlay");
  if (o.explain && o.overlay.empty()) return fail("--explain needs --overlay (it draws there)");
  if (std::string why = radius_range_error(o.params); !why.empty()) return fail(why);
  if (!o.truth_json.empty() && o.truth_dir.empty()) return fail("--truth-json needs --truth");
#if MRT_REPLAY_PUBLISH
  if (o.publish.tracked_target && !o.track) return fail("--publish-tracked needs --track (it sends the tracks)");
#endif
  r.outcome = ParseOutcome::kRun;
  return r;
}

std::string replay_help_text() {
  mrt_params d;
  mrt_params_default(&d);
  const char* bayer = mrt_bayer_name(d.bayer);
  std::ostringstream h;
  h << "Usage: mrt-replay [options] INPUT...\n"
       "Tracks recorded raw Bayer frames offline and prints one JSON line of poses\n"
       "per frame (shared/MARKER.md).\n"
       "\n"
       "INPUT is a folder of .pgm/.png frames (taken in name order), a single image\n"
       "file, or a lossless video of 8-bit mosaics (FFV1 in .mkv). Several INPUTs\n"
       "are replayed one after the other.\n"
       "\n"
       "Tracker (defaults from the library):\n"
       "  --radius R            outer ring radius in px at full resolution, "
    << radius_range_text()
    << ",\n"
       "                        or 0: estimated from the first frame with rings in it\n"
       "                        (each line's radius_px says what was used) ["
    << number_text(d.radius_px)
    << "]\n"
       "  --radius-min PX       smallest ring radius reported, "
    << radius_range_text() << ", 0 = " << number_text(MRT_RADIUS_RANGE_LOW)
    << " x R ["
    << number_text(d.radius_min_px)
    << "]\n"
       "  --radius-max PX       largest ring radius reported, "
    << radius_range_text() << ", 0 = " << number_text(MRT_RADIUS_RANGE_HIGH)
    << " x R ["
    << number_text(d.radius_max_px)
    << "]\n"
       "  --bayer PATTERN       GRBG, RGGB, BGGR or GBRG ["
    << (bayer ? bayer : "?")
    << "]\n"
       "  --colors LIST         ring colours: red, or red,blue ["
    << (d.num_colors == 2 ? "red,blue" : "red")
    << "]\n"
       "  --detector NAME       csw (circle scanning window) or cht (Hough) ["
    << detector_name(d.detector)
    << "]\n"
       "  --votes N             points on the detection circle, 16 or 32 ["
    << d.votes
    << "]\n"
       "  --no-downscale        detect at full resolution ["
    << (d.downscale ? "downscale 2x" : "full resolution")
    << "]\n"
       "  --repeated-ids        several robots may carry one ID [each ID is on one\n"
       "                        robot at most: two robots read as one ID lose it,\n"
       "                        but for a far better read, and a robot whose cells\n"
       "                        leave a few IDs, all but one held by others, gets\n"
       "                        that one]\n"
       "  --no-white-balance    read the colours as they are [automatic white balance\n"
       "                        per region: gains measured on each frame's floor]\n"
       "  --white-balance-grid CxR  white balance regions across and down the frame,\n"
       "                        1.."
    << MRT_WHITE_BALANCE_MAX_REGIONS << " each ["
    << d.white_balance_cols << "x" << d.white_balance_rows
    << ": the 2 x 2 camera tiles]\n"
       "  --sobel-threshold N   edge threshold 1..255 ["
    << d.sobel_threshold
    << "]\n"
       "  --threads N           pose decoding threads, 0 = all cores ["
    << d.decode_threads
    << "]\n"
       "  --inflight K          frames tracked at once, each on its own tracker and\n"
       "                        OpenCL queue, so uploads, kernels and decoding of\n"
       "                        neighbouring frames overlap [2]\n"
       "  --device SPEC         OpenCL device: cpu, gpu, pocl, N[:M], a name part, or a\n"
       "                        program binary named by a path with a '/' (./k.bin)\n"
       "                        or binary:FILE [$MRT_DEVICE, else the first GPU]\n"
       "\n"
       "Input:\n"
       "  --tiles               the four INPUTs are cameras 0..3 tiled 2 x 2 (0 top-left,\n"
       "                        1 top-right, 2 bottom-left, 3 bottom-right)\n"
       "  --calibration RIG     with --tiles: the INPUTs are the rig file's cameras, in\n"
       "                        its order (1..16, sizes as the rig says), each tracked\n"
       "                        as its own view; poses gain \"field\" {x, y mm,\n"
       "                        heading CCW from +x} and \"camera\" (MARKER.md), robots\n"
       "                        seen by two cameras reported once; the ring radius\n"
       "                        comes from the calibration (--radius is not used);\n"
       "                        --overlay draws each camera's view in a grid; --track\n"
       "                        tracks on the field (\"field\" {x, y, heading, vx, vy,\n"
       "                        omega} in mm, mm/s); --publish sends one packet per\n"
       "                        camera at field poses and the rig's geometry each second\n"
       "\n"
       "Output:\n"
       "  --output FILE         poses to FILE instead of stdout (complete only on success)\n"
       "  --csv                 CSV rows (frame,source,id,x,y,heading,confidence,radius)\n"
       "                        instead of JSON lines (which also give radius_px and the\n"
       "                        clusters rejected per reason)\n"
       "  --overlay DIR|FILE    draw the poses on colour frames: PNGs in DIR, or a\n"
       "                        video if FILE ends in .mkv (FFV1) or .avi (MJPG)\n"
       "  --overlay-crop X,Y,W,H  draw only this region of each frame\n"
       "  --explain             the overlay also draws every rejected cluster (a cyan\n"
       "                        circle of its fitted radius, or a cross, and the reason)\n"
       "  --truth DIR           score against DIR/NAME.json like shared/tools/score.py\n"
       "  --truth-json FILE     write the score as one JSON line to FILE\n"
       "  --quiet               no progress or summary on stderr\n"
       "  --track               also filter the poses over time (the library's\n"
       "                        mrt_filter): a \"tracks\" array per line, each with\n"
       "                        track (a number that stays with its robot), id, x, y,\n"
       "                        heading, vx, vy (px/s), omega (rad/s), visibility\n"
       "  --fps F               the frames' rate, for --track's frame times [30]; an\n"
       "                        mrt-live recording (DIR/camN with DIR/frames.jsonl)\n"
       "                        is timed by its capture times instead\n"
#if MRT_REPLAY_PUBLISH
    << publish::publish_help_text() <<
#endif
       "  --help, --version\n"
       "\n"
       "Robots whose barcode cannot be read have id -1, those without a readable\n"
       "pentagon a null heading. The summary on stderr counts them and the rejected\n"
       "clusters per reason, and when frames came out empty or mostly rejected it\n"
       "names the likely cause (radius, Bayer pattern or colours, focus).\n"
       "\n"
       "Exit status: 0 on success, 1 on bad input or a tracking failure, 2 on a bad\n"
       "command line.\n";
  return h.str();
}

}  // namespace mrt::replay

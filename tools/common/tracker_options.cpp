#include "tracker_options.hpp"

#include <cstdio>

namespace mrt::tools {
namespace {

using Spec = OptionSpec<TrackerOptions>;
using ParamsSpec = OptionSpec<mrt_params>;

// The library's range of radii, never a wider one of our own.
const NumberRange kRadiusRange{MRT_RADIUS_MIN_PX, MRT_RADIUS_MAX_PX};

// A radius in px within the library's range, or 0, which means `zero_means`.
RangedOptionSpec<TrackerOptions> radius_spec(float mrt_params::*field, const std::string& zero_means) {
  const std::string expects = "expects a radius in px (" + kRadiusRange.text() + "), " + zero_means;
  return {{true,
           [field, expects](const std::string& v, TrackerOptions& o) -> std::string {
             double r;
             if (!parse_float(v, 0, kRadiusRange.hi, r) || (r != 0 && !kRadiusRange.contains(r))) return expects;
             o.params.*field = static_cast<float>(r);
             return "";
           }},
          kRadiusRange.text()};
}

Spec bayer_spec() {
  return {true, [](const std::string& v, TrackerOptions& o) -> std::string {
            if (mrt_bayer_parse(v.c_str(), &o.params.bayer) != MRT_SUCCESS) return "expects GRBG, RGGB, BGGR or GBRG";
            o.bayer_given = true;
            return "";
          }};
}

// 16 or 32 points: a choice of two numbers, read as numbers ("016" too).
ParamsSpec votes_spec() {
  return {true, [](const std::string& v, mrt_params& p) -> std::string {
            long n;
            if (!parse_int(v, 16, 32, n) || (n != 16 && n != 32)) return "expects 16 or 32";
            p.votes = static_cast<int>(n);
            return "";
          }};
}

RangedOptionSpec<mrt_params> white_balance_grid_spec() {
  const NumberRange regions{1, MRT_WHITE_BALANCE_MAX_REGIONS};
  const std::string expects = "expects COLSxROWS, each " + regions.text() + " (e.g. 2x2)";
  return {{true,
           [regions, expects](const std::string& v, mrt_params& p) -> std::string {
             const size_t x = v.find('x');
             if (x == std::string::npos) return expects;
             long cols, rows;
             if (!parse_int(v.substr(0, x), static_cast<long>(regions.lo), static_cast<long>(regions.hi), cols) ||
                 !parse_int(v.substr(x + 1), static_cast<long>(regions.lo), static_cast<long>(regions.hi), rows))
               return expects;
             p.white_balance_cols = static_cast<int>(cols);
             p.white_balance_rows = static_cast<int>(rows);
             return "";
           }},
          regions.text()};
}

// Any text: "" means the default device, as when the option is left out.
Spec device_spec() {
  return {true, [](const std::string& v, TrackerOptions& o) -> std::string {
            o.device = v;
            return "";
          }};
}

const char* detector_name(mrt_detector d) { return d == MRT_DETECTOR_CHT ? "cht" : "csw"; }

}  // namespace

TrackerOptions default_tracker_options() {
  TrackerOptions t;
  mrt_params_default(&t.params);
  return t;
}

OptionList<TrackerOptions> tracker_option_list() {
  mrt_params d;
  mrt_params_default(&d);
  const char* bayer = mrt_bayer_name(d.bayer);
  const auto params = &TrackerOptions::params;
  const auto number = option_number_text;
  // The range's factors are floats: their own digits, not a double's.
  const auto factor = [](float v) {
    char b[16];
    std::snprintf(b, sizeof b, "%.6g", static_cast<double>(v));
    return std::string(b);
  };
  OptionList<TrackerOptions> l;
  l.add("--radius", "R", radius_spec(&mrt_params::radius_px, "or 0 to estimate it from the frames"),
        "outer ring radius in px at full resolution, {range},\n"
        "or 0: estimated from the first frame with rings in it\n"
        "(each line's radius_px says what was used) [" +
            number(d.radius_px) + "]");
  l.add("--radius-min", "PX",
        radius_spec(&mrt_params::radius_min_px, "or 0 for " + factor(MRT_RADIUS_RANGE_LOW) + " x --radius"),
        "smallest ring radius reported, {range}, 0 = " + factor(MRT_RADIUS_RANGE_LOW) + " x R [" +
            number(d.radius_min_px) + "]");
  l.add("--radius-max", "PX",
        radius_spec(&mrt_params::radius_max_px, "or 0 for " + factor(MRT_RADIUS_RANGE_HIGH) + " x --radius"),
        "largest ring radius reported, {range}, 0 = " + factor(MRT_RADIUS_RANGE_HIGH) + " x R [" +
            number(d.radius_max_px) + "]");
  l.add("--bayer", "PATTERN", bayer_spec(),
        std::string("GRBG, RGGB, BGGR or GBRG [") + (bayer ? bayer : "?") + "]");
  l.add("--colors", "LIST", part_option(params, choice_option(&mrt_params::num_colors, {{"red", 1}, {"red,blue", 2}})),
        std::string("ring colours, {range} [") + (d.num_colors == 2 ? "red,blue" : "red") + "]");
  l.add("--detector", "NAME",
        part_option(params, choice_option(&mrt_params::detector, {{"csw", MRT_DETECTOR_CSW}, {"cht", MRT_DETECTOR_CHT}})),
        std::string("{range}: csw, circle scanning window; cht, Hough [") + detector_name(d.detector) + "]");
  l.add("--votes", "N", part_option(params, votes_spec()),
        "points on the detection circle, 16 or 32 [" + std::to_string(d.votes) + "]");
  l.add_switch("--no-downscale", part_option(params, set_option(&mrt_params::downscale, 0)),
               std::string("detect at full resolution [") + (d.downscale ? "downscale 2x" : "full resolution") + "]");
  l.add_switch("--repeated-ids", part_option(params, set_option(&mrt_params::unique_ids, 0)),
               "several robots may carry one ID [each ID is on one\n"
               "robot at most: two robots read as one ID lose it,\n"
               "but for a far better read, and a robot whose cells\n"
               "leave a few IDs, all but one held by others, gets\n"
               "that one]");
  l.add_switch("--no-white-balance", part_option(params, set_option(&mrt_params::white_balance, 0)),
               "read the colours as they are [automatic white balance\n"
               "per region: gains measured on each frame's floor]");
  l.add("--white-balance-grid", "CxR", part_option(params, white_balance_grid_spec()),
        "white balance regions across and down the frame,\n"
        "{range} each [" +
            std::to_string(d.white_balance_cols) + "x" + std::to_string(d.white_balance_rows) +
            ": the 2 x 2 camera tiles]");
  l.add("--sobel-threshold", "N",
        part_option(params, integer_in(&mrt_params::sobel_threshold, {1, 255}, "expects a number in {range}")),
        "edge threshold {range} [" + std::to_string(d.sobel_threshold) + "]");
  l.add("--threads", "N",
        part_option(params,
                    integer_in(&mrt_params::decode_threads, {0, 256}, "expects a number in {range} (0 = all cores)")),
        "pose decoding threads, {range}, 0 = all cores [" + std::to_string(d.decode_threads) + "]");
  l.add("--device", "SPEC", device_spec(),
        "OpenCL device: cpu, gpu, pocl, N[:M], a name part, or a\n"
        "program binary named by a path with a '/' (./k.bin)\n"
        "or binary:FILE [$MRT_DEVICE, else the first GPU]");
  return l;
}

std::string tracker_options_error(const TrackerOptions& tracker) {
  const mrt_params& p = tracker.params;
  const auto number = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return std::string(b);
  };
  const double lo = p.radius_min_px > 0 ? p.radius_min_px : MRT_RADIUS_RANGE_LOW * p.radius_px;
  const double hi = p.radius_max_px > 0 ? p.radius_max_px : MRT_RADIUS_RANGE_HIGH * p.radius_px;
  if (p.radius_min_px > 0 && p.radius_max_px > 0 && lo > hi)
    return "--radius-min " + number(lo) + " is above --radius-max " + number(hi);
  if (p.radius_px > 0 && (p.radius_px < lo || p.radius_px > hi))
    return "--radius " + number(p.radius_px) + " lies outside the radius range " + number(lo) + ".." + number(hi) +
           " px of --radius-min/--radius-max";
  return "";
}

}  // namespace mrt::tools

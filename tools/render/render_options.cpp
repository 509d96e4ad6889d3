#include "render_options.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "option_help.hpp"

namespace mrt::render {
namespace {

using O = RenderOptions;
using Row = tools::OptionRow<O>;
using Spec = tools::RangedOptionSpec<O>;

// A spec whose handler is `handle` and whose help shows `range`.
Spec spec_of(std::string range, tools::OptionHandler<O> handle) {
  Spec s;
  s.takes_value = true;
  s.range = std::move(range);
  s.handle = std::move(handle);
  return s;
}

// The whole text as a number in lo..hi, or false.
bool number_in(const std::string& text, double lo, double hi, double& out) {
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() && out >= lo && out <= hi;
}

// Comma-separated numbers, each in lo..hi; false at the first that is not.
bool numbers_in(const std::string& text, double lo, double hi, std::vector<double>& out) {
  out.clear();
  for (size_t start = 0;;) {
    const size_t comma = text.find(',', start);
    double v = 0;
    if (!number_in(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start), lo, hi, v))
      return false;
    out.push_back(v);
    if (comma == std::string::npos) return true;
    start = comma + 1;
  }
}

template <class Part, class T>
Spec number(Part O::*part, T Part::*field, double lo, double hi, const char* what) {
  return tools::part_option(part, tools::ranged_number_option(field, lo, hi, what));
}

template <class Part, class T>
Spec count(Part O::*part, T Part::*field, long long lo, long long hi, const char* what) {
  return tools::part_option(part, tools::integer_option(field, lo, hi, what));
}

// "V", "v0,v1,v2,v3" or "LO..HI" (the help's [cam]), each in lo..hi.
Spec camera_range(CameraRange OpticsSpec::*field, double lo, double hi) {
  const std::string range = tools::range_text(lo, hi);
  return spec_of(range, [=](const std::string& v, O& o) -> std::string {
    const std::string expects = "expects one value, four comma-separated values (cameras TL,TR,BL,BR) or a range "
                                "LO..HI, each in " + range;
    const size_t dots = v.find("..");
    if (dots != std::string::npos) {
      double a = 0, b = 0;
      if (!number_in(v.substr(0, dots), lo, hi, a) || !number_in(v.substr(dots + 2), lo, hi, b)) return expects;
      if (b < a) return "expects a range LO..HI with LO <= HI";
      o.optics.*field = drawn_from(a, b);
      return "";
    }
    std::vector<double> values;
    if (!numbers_in(v, lo, hi, values) || (values.size() != 1 && values.size() != 4)) return expects;
    if (values.size() == 1) {
      o.optics.*field = same_for_all(values[0]);
      return "";
    }
    CameraRange r{};
    for (int k = 0; k < 4; ++k) r.lo[k] = r.hi[k] = values[k];
    o.optics.*field = r;
    return "";
  });
}

// "AxB": two numbers, each in lo..hi, into a and b.
bool pair_in(const std::string& v, double lo, double hi, double& a, double& b) {
  const size_t x = v.find('x');
  return x != std::string::npos && number_in(v.substr(0, x), lo, hi, a) && number_in(v.substr(x + 1), lo, hi, b);
}

std::vector<Row> option_rows() {
  using tools::help_paragraph;
  using tools::option_row;
  const std::string gain_range = tools::range_text(0, 16), wb_gain_range = tools::range_text(0, 4);
  return {
      help_paragraph<O>("\n"),
      option_row<O>({"--out"}, "DIR", "output folder (created if missing)", tools::text_option(&O::out_dir, "a folder")),
      option_row<O>({"--frames"}, "N", "number of frames, {range} (default 1)",
                    tools::integer_option(&O::frames, 1, 1000000, "a frame count")),
      option_row<O>({"--width"}, "W", "frame width in px, {range} (default 2048)",
                    tools::noting_given(&O::size_asked, count(&O::layout, &LayoutSpec::width, 8, 32768, "a width in px"))),
      option_row<O>({"--height"}, "H", "frame height in px, {range} (default 2048)",
                    tools::noting_given(&O::size_asked, count(&O::layout, &LayoutSpec::height, 8, 32768, "a height in px"))),
      option_row<O>({"--robots"}, "N", "robots per frame, {range} (default 64)",
                    count(&O::layout, &LayoutSpec::robots, 0, 100000, "a robot count")),
      option_row<O>({"--radius"}, "R", "marker ring radius in px, {range} (default 13)",
                    number(&O::layout, &LayoutSpec::radius_px, 2, 1000, "a radius in px")),
      option_row<O>({"--bayer"}, "P", "{range} (default GRBG)",
                    spec_of("GRBG|RGGB|BGGR|GBRG", [](const std::string& v, O& o) -> std::string {
                      if (mrt_bayer_parse(v.c_str(), &o.bayer) != MRT_SUCCESS) return "expects GRBG, RGGB, BGGR or GBRG";
                      return "";
                    })),
      option_row<O>({"--blue-fraction"}, "F", "share of blue rings, {range} (default 0)",
                    number(&O::layout, &LayoutSpec::blue_fraction, 0, 1, "a share")),
      option_row<O>({"--touching"}, "F", "share of robots in touching pairs, {range} (default 0.3)",
                    number(&O::layout, &LayoutSpec::touching_fraction, 0, 1, "a share")),
      option_row<O>({"--no-seams"}, "", "do not put robots on the 2x2 camera seams",
                    tools::OptionSpec<O>{false, [](const std::string&, O& o) -> std::string {
                                           o.layout.across_seams = false;
                                           return "";
                                         }}),
      option_row<O>({"--distractors"}, "N", "red shapes that are not markers, {range} (default 3)",
                    tools::noting_given(&O::distractors_asked,
                                        count(&O::layout, &LayoutSpec::distractors, 0, 10000, "a count"))),
      option_row<O>({"--light"}, "G", "lighting variation +-G, {range} (default 0.15)",
                    number(&O::imaging, &SceneSpec::light_gradient, 0, 0.99, "a variation")),
      option_row<O>({"--gain"}, "g0,g1,g2,g3", "per-camera gain, cameras TL,TR,BL,BR, each {range} (default 1,1,1,1)",
                    spec_of(gain_range, [gain_range](const std::string& v, O& o) -> std::string {
                      std::vector<double> g;
                      if (!numbers_in(v, 0, 16, g) || g.size() != 4)
                        return "expects four comma-separated numbers, each in " + gain_range;
                      for (int k = 0; k < 4; ++k) o.imaging.camera_gain[k] = g[k];
                      return "";
                    })),
      option_row<O>({"--seed"}, "S", "random seed, {range} (default 1); frame i uses S and i",
                    spec_of("0.." + std::to_string(std::numeric_limits<uint64_t>::max()),
                            [](const std::string& v, O& o) -> std::string {
                              char* end = nullptr;
                              errno = 0;
                              const unsigned long long s = std::strtoull(v.c_str(), &end, 10);
                              if (v.empty() || v[0] == '-' || end != v.c_str() + v.size() || errno != 0)
                                return "expects a non-negative integer";
                              o.seed = s;
                              return "";
                            })),
      option_row<O>({"--from-truth"}, "FILE",
                    "render the robots of an existing truth file (its size, pattern and radius; no distractors; "
                    "the robots stay where it says, in the undistorted scene)",
                    tools::text_option(&O::from_truth, "a truth file")),
      tools::help_paragraph<O>(
          "\n"
          "Sequences (--sequence): robots keep their IDs over the frames and drive\n"
          "smooth paths forward (heading = direction of travel): segments of constant\n"
          "velocity, turns and accelerations, bouncing off the walls (the frame edge\n"
          "less 1.5 R) and off each other (centres never under 2 R). --touching F asks\n"
          "for F * robots / 2 touching pairs: they drive in convoy, straight, 2.0..2.1 R\n"
          "apart, 0.5..1.5 s, then turn apart; two robots that meet form a new one while\n"
          "fewer convoys drive. Robots put on a camera seam head across it. Truth per\n"
          "frame as shared/testdata/seq16: \"fps\", and per robot \"vx\", \"vy\" (px/s at\n"
          "mid-exposure) and \"visible\" (false when hidden); the ID is the real one.\n"
          "The floor and lighting stay, the noise is each frame's own. Lens distortion\n"
          "and radius scales are refused (robots cross the seams). --distractors is 0\n"
          "unless given (robots would drive over them, seq16 has none).\n"),
      option_row<O>({"--sequence"}, "", "render a sequence (options below need it)", tools::flag_option(&O::sequence)),
      // arv-camera-test's --frequency: frames per second.
      option_row<O>({"--fps", "--frequency"}, "F", "frames per second, {range} (default 30)",
                    number(&O::seq_spec, &SequenceSpec::fps, 0.1, 10000, "frames per second")),
      option_row<O>({"--max-speed"}, "V", "top speed in px/s, {range} (default 340); the slowest is 0.3 V",
                    number(&O::seq_spec, &SequenceSpec::max_speed_px_s, 0.001, 100000, "px/s")),
      option_row<O>({"--max-turn"}, "W", "top turn rate in rad/s, {range} (default 1.5)",
                    number(&O::seq_spec, &SequenceSpec::max_turn_rad_s, 0, 100, "rad/s")),
      option_row<O>({"--max-accel"}, "A", "top acceleration in px/s^2, {range} (default 400)",
                    number(&O::seq_spec, &SequenceSpec::max_accel_px_s2, 0, 1e6, "px/s^2")),
      option_row<O>({"--exposure-ms"}, "T",
                    "motion blur: each marker smeared over velocity * T, {range} (default 0: sharp); "
                    "--motion-blur is for single frames",
                    number(&O::seq_spec, &SequenceSpec::exposure_ms, 0, 1000, "milliseconds")),
      option_row<O>({"--misprint-fraction"}, "F",
                    "share of (frame, robot) markers printed that frame with one wrong barcode cell (a code no "
                    "robot wears where one cell gives one), {range} (default 0)",
                    number(&O::seq_spec, &SequenceSpec::misprint_fraction, 0, 1, "a share")),
      option_row<O>({"--hide-fraction"}, "F",
                    "share of (frame, robot) markers not drawn that frame, as if occluded, {range} (default 0)",
                    number(&O::seq_spec, &SequenceSpec::hide_fraction, 0, 1, "a share")),
      option_row<O>({"--hide-robot"}, "ID:FROM:TO",
                    "hide the robot of truth ID over frames FROM..TO, both included (0.3 s at 30 fps: 10:18); "
                    "repeatable",
                    tools::OptionSpec<O>{true, [](const std::string& v, O& o) -> std::string {
                                           HiddenSpan span;
                                           std::string why;
                                           if (!parse_hidden_span(v, span, why)) return why;
                                           o.seq_spec.hidden_spans.push_back(span);
                                           return "";
                                         }}),
      tools::help_paragraph<O>(
          "\n"
          "Calibrated rigs (--rig-cameras or --rig): one field scene (robots at field\n"
          "positions, mm; MARKER.md's field frame) through N calibrated cameras: each\n"
          "camera pixel is undistorted (OpenCV model) and its ray met with the marker\n"
          "plane, so rings show as the lens's distorted ellipses. Writes the layout of\n"
          "shared/testdata/rig4: DIR/rig.yaml (true calibration), DIR/truth/NAME.json\n"
          "(field truth), DIR/camK/NAME.pgm + .json (raw Bayer frame, pixel truth of the\n"
          "robots wholly in the image). --width/--height are each camera's (default\n"
          "1024), --robots up to 128, --noise, --blur, --bayer, --seed, --frames apply.\n"),
      option_row<O>({"--rig-cameras"}, "CxR",
                    "C x R cameras over the field, each {range}, at most 16 cameras, camera 0 top-left (-x, +y)",
                    spec_of(tools::range_text(1, 16), [](const std::string& v, O& o) -> std::string {
                      if (!pair_in(v, 1, 16, o.rig_cols_asked, o.rig_rows_asked))
                        return "expects CxR (e.g. 2x2), each in " + tools::range_text(1, 16);
                      o.rig_cameras_text = v;
                      return "";
                    })),
      option_row<O>({"--rig"}, "FILE", "render through this rig file's cameras instead",
                    tools::text_option(&O::rig_file, "a rig file")),
      option_row<O>({"--field-mm"}, "XxY", "field size, each {range} (default 6000x6000)",
                    spec_of(tools::range_text(100, 1e6), [](const std::string& v, O& o) -> std::string {
                      if (!pair_in(v, 100, 1e6, o.rig_set.rig.field_x_mm, o.rig_set.rig.field_y_mm))
                        return "expects XxY (e.g. 6000x6000), each in " + tools::range_text(100, 1e6);
                      return "";
                    })),
      option_row<O>({"--overlap-mm"}, "D", "neighbours' shared strip on the marker plane, {range} (1000)",
                    tools::part_option(&O::rig_set, tools::part_option(&RigSetSpec::rig,
                        tools::ranged_number_option(&RigSpec::overlap_mm, 0, 1e6, "mm")))),
      option_row<O>({"--tilt-deg"}, "T", "each camera tilted 0.5..1 x T, seeded direction, T in {range} (3)",
                    tools::part_option(&O::rig_set, tools::part_option(&RigSetSpec::rig,
                        tools::ranged_number_option(&RigSpec::tilt_deg, 0, 30, "degrees")))),
      option_row<O>({"--k1"}, "K", "radial distortion k1 of every camera, {range} (-0.17)",
                    tools::part_option(&O::rig_set, tools::part_option(&RigSetSpec::rig,
                        tools::ranged_number_option(&RigSpec::k1, -0.5, 0.5, "a coefficient")))),
      option_row<O>({"--k2"}, "K", "radial distortion k2 of every camera, {range} (0.03)",
                    tools::part_option(&O::rig_set, tools::part_option(&RigSetSpec::rig,
                        tools::ranged_number_option(&RigSpec::k2, -0.5, 0.5, "a coefficient")))),
      option_row<O>({"--camera-height-mm"}, "H", "camera centres above the floor, {range} (3300)",
                    tools::part_option(&O::rig_set, tools::part_option(&RigSetSpec::rig,
                        tools::ranged_number_option(&RigSpec::camera_height_mm, 100, 1e5, "mm")))),
      option_row<O>({"--marker-height-mm"}, "H", "marker plane above the floor, {range} (100)",
                    tools::part_option(&O::rig_set, tools::part_option(&RigSetSpec::rig,
                        tools::ranged_number_option(&RigSpec::marker_height_mm, 0, 1e4, "mm")))),
      option_row<O>({"--marker-radius-mm"}, "R", "marker ring radius, {range} (50)",
                    tools::part_option(&O::rig_set, tools::part_option(&RigSetSpec::rig,
                        tools::ranged_number_option(&RigSpec::marker_radius_mm, 1, 1000, "mm")))),
      option_row<O>({"--chessboard"}, "CxR",
                    "also DIR/chessboard/camK/NAME.pgm: a board of C x R inner corners, each whole in {range}, at "
                    "--board-poses seeded poses, with DIR/chessboard/camK/poses.json (board -> camera rvec, tvec "
                    "per image)",
                    spec_of(tools::range_text(2, 64), [](const std::string& v, O& o) -> std::string {
                      double a = 0, b = 0;
                      if (!pair_in(v, 2, 64, a, b) || a != std::floor(a) || b != std::floor(b))
                        return "expects whole CxR inner corners, each in " + tools::range_text(2, 64);
                      o.rig_set.board.cols = static_cast<int>(a);
                      o.rig_set.board.rows = static_cast<int>(b);
                      o.board_asked = true;
                      return "";
                    })),
      option_row<O>({"--board-poses"}, "N", "chessboard images per camera, {range} (12)",
                    count(&O::rig_set, &RigSetSpec::board_poses, 1, 1000, "a count")),
      option_row<O>({"--square-mm"}, "S", "the chessboard's squares, {range} (40)",
                    tools::part_option(&O::rig_set, tools::part_option(&RigSetSpec::board,
                        tools::ranged_number_option(&ChessboardSpec::square_mm, 1, 1000, "mm")))),
      tools::help_paragraph<O>(
          "\n"
          "Optics of a real rig, off by default. Options are taken in order: --optics\n"
          "sets all of them, later ones override it. Cameras are the 2x2 tiles of the\n"
          "frame. Where marked [cam], a value is one number for every camera, four\n"
          "(v0,v1,v2,v3 for TL,TR,BL,BR) or a range LO..HI from which each camera draws\n"
          "its own. Drawn values come from --seed and hold for every frame of the run.\n"),
      option_row<O>({"--optics"}, "NAME", "preset: {range} (below)",
                    spec_of("ideal|moderate|harsh", [](const std::string& v, O& o) -> std::string {
                      if (!apply_optics_preset(v, o.optics)) return "expects ideal, moderate or harsh";
                      return "";
                    })),
      option_row<O>({"--distortion"}, "D",
                    "[cam] barrel distortion about each tile's centre: the midpoint of the tile's edge shows D "
                    "closer to it (0.04 = 4 %), {range} (default 0); robots then keep clear of the seams, none "
                    "is put on them",
                    camera_range(&OpticsSpec::distortion, 0, 0.15)),
      option_row<O>({"--radius-scale"}, "S",
                    "[cam] marker radius over --radius (cameras at other heights), {range} (default 1); truth "
                    "radius_px stays R, each robot's \"radius\" is what the frame shows",
                    camera_range(&OpticsSpec::radius_scale, 0.25, 4)),
      option_row<O>({"--tilt"}, "DEG",
                    "camera tilt, {range} (default 0): markers squashed by cos(DEG) along a seed-chosen "
                    "direction per camera",
                    number(&O::optics, &OpticsSpec::tilt_deg, 0, 60, "degrees")),
      option_row<O>({"--blur"}, "S", "defocus: Gaussian sigma in px, {range} (default 0.7)",
                    number(&O::optics, &OpticsSpec::blur_sigma, 0, 50, "a sigma in px")),
      option_row<O>({"--motion-blur"}, "L",
                    "movers travel uniform 0..L px per exposure in random directions, L in {range} (default 0); "
                    "truth at mid-exposure",
                    tools::noting_given(&O::layout_motion_asked,
                                        number(&O::optics, &OpticsSpec::motion_blur_px, 0, 200, "px"))),
      option_row<O>({"--motion-fraction"}, "F", "share of robots that move, {range} (default 1)",
                    tools::noting_given(&O::layout_motion_asked,
                                        number(&O::optics, &OpticsSpec::motion_fraction, 0, 1, "a share"))),
      option_row<O>({"--cables"}, "F", "share of markers with a dark cable over them, {range} (default 0)",
                    number(&O::optics, &OpticsSpec::cable_fraction, 0, 1, "a share")),
      option_row<O>({"--cable-width"}, "W", "cable width in px, {range} (default 2)",
                    number(&O::optics, &OpticsSpec::cable_width_px, 0.5, 100, "a width in px")),
      option_row<O>({"--glints"}, "F", "share of markers with a saturating specular glint, {range} (default 0)",
                    number(&O::optics, &OpticsSpec::glint_fraction, 0, 1, "a share")),
      option_row<O>({"--exposure"}, "E",
                    "[cam] gain after blur and lighting, before noise and clipping, {range} (default 1; 2 clips "
                    "the white disc)",
                    camera_range(&OpticsSpec::exposure, 0, 16)),
      option_row<O>({"--white-balance"}, "F",
                    "per camera and channel a gain drawn from 1-F..1+F, F in {range} (default 0)",
                    spec_of(tools::range_text(0, 0.9), [](const std::string& v, O& o) -> std::string {
                      double f = 0;
                      if (!number_in(v, 0, 0.9, f)) return "expects a spread in " + tools::range_text(0, 0.9);
                      for (CameraRange& c : o.optics.white_balance) c = drawn_from(1 - f, 1 + f);
                      return "";
                    })),
      option_row<O>({"--white-balance-gains"}, "r0,g0,b0,r1,g1,b1,r2,g2,b2,r3,g3,b3",
                    "white balance gains per camera, each {range} (default all 1)",
                    spec_of(wb_gain_range, [wb_gain_range](const std::string& v, O& o) -> std::string {
                      std::vector<double> g;
                      if (!numbers_in(v, 0, 4, g) || g.size() != 12)
                        return "expects 12 comma-separated numbers (R,G,B of cameras TL,TR,BL,BR), each in " +
                               wb_gain_range;
                      for (int c = 0; c < 3; ++c)
                        for (int k = 0; k < 4; ++k)
                          o.optics.white_balance[c].lo[k] = o.optics.white_balance[c].hi[k] = g[3 * k + c];
                      return "";
                    })),
      option_row<O>({"--noise"}, "S", "read noise sigma, 8-bit levels, {range} (default 3)",
                    number(&O::optics, &OpticsSpec::noise_sigma, 0, 255, "a sigma")),
  };
}

const std::vector<std::string> kSequenceOnly = {"--fps",           "--max-speed",         "--max-turn",
                                                "--max-accel",     "--exposure-ms",       "--misprint-fraction",
                                                "--hide-fraction", "--hide-robot"};
// The rig options; all but --rig-cameras and --rig need one of those two.
const std::vector<std::string> kRigOwn = {"--rig-cameras",      "--rig",       "--field-mm",         "--overlap-mm",
                                          "--tilt-deg",         "--k1",        "--k2",               "--camera-height-mm",
                                          "--marker-height-mm", "--marker-radius-mm", "--chessboard", "--square-mm",
                                          "--board-poses"};
// What a rig run takes besides its own options; anything else would be ignored.
const std::vector<std::string> kRigAlsoTakes = {"--out",   "--frames", "--width", "--height", "--robots",
                                                "--bayer", "--noise",  "--blur",  "--seed"};
// What makes a rig, which a rig file already is.
const std::vector<std::string> kMakesRig = {"--overlap-mm",       "--tilt-deg",         "--k1",    "--k2",
                                            "--camera-height-mm", "--marker-height-mm", "--marker-radius-mm",
                                            "--width",            "--height"};

bool among(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The options that go together, as the old main checked them, in its order;
// "" when they do.
std::string combination_problem(RenderOptions& o) {
  if (o.out_dir.empty()) return "--out DIR is required (see --help)";
  std::string sequence_option, rig_option;
  for (const std::string& name : o.options_seen) {
    if (sequence_option.empty() && among(kSequenceOnly, name)) sequence_option = name;
    if (rig_option.empty() && among(kRigOwn, name) && name != "--rig-cameras" && name != "--rig") rig_option = name;
  }
  if (!o.sequence && !sequence_option.empty()) return sequence_option + " needs --sequence (see --help)";
  if (o.sequence && !o.from_truth.empty()) return "--from-truth and --sequence do not go together";
  if (!o.rig_mode() && !rig_option.empty()) return rig_option + " needs --rig-cameras or --rig (see --help)";
  if (!o.rig_mode()) {
    if (o.sequence && o.layout_motion_asked)
      return "--sequence blurs markers along their velocity: use --exposure-ms, not --motion-blur or "
             "--motion-fraction";
    return "";
  }
  if (!o.rig_cameras_text.empty()) {
    const double c = o.rig_cols_asked, r = o.rig_rows_asked;
    if (c != std::floor(c) || r != std::floor(r) || c * r > 16)
      return "--rig-cameras wants CxR whole, at most 16 cameras, got '" + o.rig_cameras_text + "'";
    o.rig_set.rig.cols = static_cast<int>(c);
    o.rig_set.rig.rows = static_cast<int>(r);
  }
  if (!o.rig_cameras_text.empty() && !o.rig_file.empty()) return "--rig-cameras and --rig do not go together";
  if (o.sequence || !o.from_truth.empty())
    return "--rig-cameras/--rig render single field scenes: no --sequence or --from-truth";
  for (const std::string& name : o.options_seen) {
    if (!among(kRigOwn, name) && !among(kRigAlsoTakes, name))
      return name + " does not apply to --rig-cameras/--rig (see --help)";
    if ((name == "--square-mm" || name == "--board-poses") && !o.board_asked) return name + " needs --chessboard";
  }
  if (!o.rig_file.empty())
    for (const std::string& name : o.options_seen)
      if (among(kMakesRig, name))
        return name + " makes a rig: it does not go with --rig FILE, whose cameras are rendered as they are";
  return "";
}

}  // namespace

tools::ParseOutcome parse_render_options(const std::vector<std::string>& args, RenderOptions& out,
                                         std::string& error) {
  std::vector<std::string> inputs;
  const tools::ParseOutcome outcome =
      tools::parse_with_table(args, tools::table_of(option_rows(), &RenderOptions::options_seen), out, inputs, error);
  if (outcome != tools::ParseOutcome::kRun) return outcome;
  if (!inputs.empty()) {
    error = "unexpected argument '" + inputs.front() + "' (see --help)";
    return tools::ParseOutcome::kError;
  }
  error = combination_problem(out);
  return error.empty() ? outcome : tools::ParseOutcome::kError;
}

std::string render_help_text() {
  return "usage: mrt-render --out DIR [options]\n"
         "Renders synthetic raw Bayer frames of marked robots (shared/MARKER.md)\n"
         "and writes DIR/NNNNNN.pgm with its ground truth DIR/NNNNNN.json.\n" +
         tools::help_with_version_of(option_rows()) +
         "Presets:\n"
         "  ideal     the defaults above\n"
         "  moderate  --distortion 0.06 --radius-scale 0.95..1.05 --tilt 10 --blur 1.0\n"
         "            --motion-blur 4 --cables 0.1 --cable-width 2 --glints 0.1\n"
         "            --exposure 0.7..1.4 --white-balance 0.1 --noise 4\n"
         "  harsh     --distortion 0.10 --radius-scale 0.9..1.1 --tilt 20 --blur 1.6\n"
         "            --motion-blur 8 --cables 0.3 --cable-width 4 --glints 0.3\n"
         "            --exposure 0.5..1.8 --white-balance 0.3 --noise 8\n";
}

}  // namespace mrt::render

// mrt-render: writes synthetic Bayer frames and their ground truth in the
// shared/MARKER.md format (DIR/000000.pgm + DIR/000000.json, ...).
#include <cerrno>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "marker_renderer.hpp"
#include "optics_spec.hpp"
#include "pgm_io.hpp"
#include "rig_set_writer.hpp"
#include "scene_truth.hpp"
#include "sequence_scene.hpp"
#include "truth_json.hpp"

namespace {

const char kUsage[] =
    "usage: mrt-render --out DIR [options]\n"
    "Renders synthetic raw Bayer frames of marked robots (shared/MARKER.md)\n"
    "and writes DIR/NNNNNN.pgm with its ground truth DIR/NNNNNN.json.\n"
    "\n"
    "  --out DIR            output folder (created if missing)\n"
    "  --frames N           number of frames (default 1)\n"
    "  --width W --height H frame size in px (default 2048 x 2048)\n"
    "  --robots N           robots per frame (default 64)\n"
    "  --radius R           marker ring radius in px (default 13)\n"
    "  --bayer P            GRBG, RGGB, BGGR or GBRG (default GRBG)\n"
    "  --blue-fraction F    share of blue rings, 0..1 (default 0)\n"
    "  --touching F         share of robots in touching pairs, 0..1 (default 0.3)\n"
    "  --no-seams           do not put robots on the 2x2 camera seams\n"
    "  --distractors N      red shapes that are not markers (default 3)\n"
    "  --light G            lighting variation +-G, 0..1 (default 0.15)\n"
    "  --gain g0,g1,g2,g3   per-camera gain, cameras TL,TR,BL,BR (default 1,1,1,1)\n"
    "  --seed S             random seed (default 1); frame i uses S and i\n"
    "  --from-truth FILE    render the robots of an existing truth file\n"
    "                       (its size, pattern and radius; no distractors; the\n"
    "                       robots stay where it says, in the undistorted scene)\n"
    "  --help               this text\n"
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
    "unless given (robots would drive over them, seq16 has none).\n"
    "  --sequence           render a sequence (options below need it)\n"
    "  --fps F              frames per second (default 30)\n"
    "  --max-speed V        top speed in px/s (default 340); the slowest is 0.3 V\n"
    "  --max-turn W         top turn rate in rad/s (default 1.5)\n"
    "  --max-accel A        top acceleration in px/s^2 (default 400)\n"
    "  --exposure-ms T      motion blur: each marker smeared over velocity * T\n"
    "                       (default 0: sharp); --motion-blur is for single frames\n"
    "  --misprint-fraction F  share of (frame, robot) markers printed that frame\n"
    "                       with one wrong barcode cell (a code no robot wears\n"
    "                       where one cell gives one), 0..1 (default 0)\n"
    "  --hide-fraction F    share of (frame, robot) markers not drawn that frame,\n"
    "                       as if occluded, 0..1 (default 0)\n"
    "  --hide-robot ID:FROM:TO  hide the robot of truth ID over frames FROM..TO,\n"
    "                       both included (0.3 s at 30 fps: 10:18); repeatable\n"
    "\n"
    "Calibrated rigs (--rig-cameras or --rig): one field scene (robots at field\n"
    "positions, mm; MARKER.md's field frame) through N calibrated cameras: each\n"
    "camera pixel is undistorted (OpenCV model) and its ray met with the marker\n"
    "plane, so rings show as the lens's distorted ellipses. Writes the layout of\n"
    "shared/testdata/rig4: DIR/rig.yaml (true calibration), DIR/truth/NAME.json\n"
    "(field truth), DIR/camK/NAME.pgm + .json (raw Bayer frame, pixel truth of the\n"
    "robots wholly in the image). --width/--height are each camera's (default\n"
    "1024), --robots up to 128, --noise, --blur, --bayer, --seed, --frames apply.\n"
    "  --rig-cameras CxR    C x R cameras over the field, camera 0 top-left (-x, +y)\n"
    "  --rig FILE           render through this rig file's cameras instead\n"
    "  --field-mm XxY       field size (default 6000x6000)\n"
    "  --overlap-mm D       neighbours' shared strip on the marker plane (1000)\n"
    "  --tilt-deg T         each camera tilted 0.5..1 x T, seeded direction (3)\n"
    "  --k1 K --k2 K        radial distortion of every camera (-0.17, 0.03)\n"
    "  --camera-height-mm H camera centres above the floor (3300)\n"
    "  --marker-height-mm H --marker-radius-mm R  (100, 50)\n"
    "  --chessboard CxR     also DIR/chessboard/camK/NAME.pgm: a board of C x R\n"
    "                       inner corners at --board-poses seeded poses (12), with\n"
    "                       DIR/chessboard/camK/poses.json (board -> camera rvec,\n"
    "                       tvec per image); --square-mm S its squares (40)\n"
    "\n"
    "Optics of a real rig, off by default. Options are taken in order: --optics\n"
    "sets all of them, later ones override it. Cameras are the 2x2 tiles of the\n"
    "frame. Where marked [cam], a value is one number for every camera, four\n"
    "(v0,v1,v2,v3 for TL,TR,BL,BR) or a range LO..HI from which each camera draws\n"
    "its own. Drawn values come from --seed and hold for every frame of the run.\n"
    "  --optics NAME        preset: ideal, moderate or harsh (below)\n"
    "  --distortion D       [cam] barrel distortion about each tile's centre: the\n"
    "                       midpoint of the tile's edge shows D closer to it\n"
    "                       (0.04 = 4 %), 0..0.15 (default 0); robots then keep\n"
    "                       clear of the seams, none is put on them\n"
    "  --radius-scale S     [cam] marker radius over --radius (cameras at other\n"
    "                       heights), 0.25..4 (default 1); truth radius_px stays R,\n"
    "                       each robot's \"radius\" is what the frame shows\n"
    "  --tilt DEG           camera tilt, 0..60 (default 0): markers squashed by\n"
    "                       cos(DEG) along a seed-chosen direction per camera\n"
    "  --blur S             defocus: Gaussian sigma in px, 0..50 (default 0.7)\n"
    "  --motion-blur L      movers travel uniform 0..L px per exposure in random\n"
    "                       directions, 0..200 (default 0); truth at mid-exposure\n"
    "  --motion-fraction F  share of robots that move, 0..1 (default 1)\n"
    "  --cables F           share of markers with a dark cable over them, 0..1\n"
    "                       (default 0)\n"
    "  --cable-width W      cable width in px, 0.5..100 (default 2)\n"
    "  --glints F           share of markers with a saturating specular glint,\n"
    "                       0..1 (default 0)\n"
    "  --exposure E         [cam] gain after blur and lighting, before noise and\n"
    "                       clipping, 0..16 (default 1; 2 clips the white disc)\n"
    "  --white-balance F    per camera and channel a gain drawn from 1-F..1+F,\n"
    "                       0..0.9 (default 0)\n"
    "  --white-balance-gains r0,g0,b0,r1,g1,b1,r2,g2,b2,r3,g3,b3\n"
    "                       white balance gains per camera, 0..4 (default all 1)\n"
    "  --noise S            read noise sigma, 8-bit levels, 0..255 (default 3)\n"
    "Presets:\n"
    "  ideal     the defaults above\n"
    "  moderate  --distortion 0.06 --radius-scale 0.95..1.05 --tilt 10 --blur 1.0\n"
    "            --motion-blur 4 --cables 0.1 --cable-width 2 --glints 0.1\n"
    "            --exposure 0.7..1.4 --white-balance 0.1 --noise 4\n"
    "  harsh     --distortion 0.10 --radius-scale 0.9..1.1 --tilt 20 --blur 1.6\n"
    "            --motion-blur 8 --cables 0.3 --cable-width 4 --glints 0.3\n"
    "            --exposure 0.5..1.8 --white-balance 0.3 --noise 8\n";

[[noreturn]] void die(const std::string& msg) {
  std::fprintf(stderr, "mrt-render: %s\n", msg.c_str());
  std::exit(2);
}

double parse_double(const std::string& opt, const char* s, double lo, double hi) {
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(s, &end);
  if (end == s || *end || errno || !(v >= lo && v <= hi))
    die(opt + " wants a number in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got '" + s + "'");
  return v;
}

long parse_int(const std::string& opt, const char* s, long lo, long hi) {
  char* end = nullptr;
  errno = 0;
  long v = std::strtol(s, &end, 10);
  if (end == s || *end || errno || v < lo || v > hi)
    die(opt + " wants an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got '" + s + "'");
  return v;
}

// Comma-separated numbers, each in lo..hi.
std::vector<double> parse_list(const std::string& opt, const std::string& s, double lo, double hi) {
  std::vector<double> values;
  for (size_t start = 0;;) {
    const size_t comma = s.find(',', start);
    values.push_back(parse_double(opt, s.substr(start, comma - start).c_str(), lo, hi));
    if (comma == std::string::npos) return values;
    start = comma + 1;
  }
}

// "V", "v0,v1,v2,v3" or "LO..HI" (see --help's [cam]).
mrt::render::CameraRange parse_camera_range(const std::string& opt, const std::string& s, double lo,
                                            double hi) {
  const size_t dots = s.find("..");
  if (dots != std::string::npos) {
    const double a = parse_double(opt, s.substr(0, dots).c_str(), lo, hi);
    const double b = parse_double(opt, s.substr(dots + 2).c_str(), lo, hi);
    if (b < a) die(opt + " wants a range LO..HI with LO <= HI, got '" + s + "'");
    return mrt::render::drawn_from(a, b);
  }
  const std::vector<double> v = parse_list(opt, s, lo, hi);
  if (v.size() == 1) return mrt::render::same_for_all(v[0]);
  if (v.size() != 4)
    die(opt + " wants one value, four comma-separated values (cameras TL,TR,BL,BR) or a range " +
        "LO..HI, got '" + s + "'");
  mrt::render::CameraRange r{};
  for (int k = 0; k < 4; ++k) r.lo[k] = r.hi[k] = v[k];
  return r;
}

uint64_t parse_seed(const char* s) {
  char* end = nullptr;
  errno = 0;
  unsigned long long v = std::strtoull(s, &end, 10);
  if (end == s || *end || errno || s[0] == '-') die(std::string("--seed wants a non-negative integer, got '") + s + "'");
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir, from_truth;
  long frames = 1;
  mrt::render::LayoutSpec layout;
  mrt::render::SceneSpec imaging;  // imaging fields only; the layout fills the rest
  mrt::render::OpticsSpec optics;
  mrt_bayer bayer = MRT_BAYER_GRBG;
  uint64_t seed = 1;
  bool sequence = false, layout_motion_asked = false, distractors_asked = false;
  mrt::render::SequenceSpec seq_spec;
  std::string sequence_option;  // the first sequence-only option seen, for the error without --sequence
  mrt::render::RigSetSpec rig_set;
  std::string rig_option;       // the first rig-only option seen, for the error without a rig
  std::string rig_file;
  bool rig_cameras_asked = false, size_asked = false, board_asked = false;
  std::vector<std::string> options_seen;  // for the options a rig run does not take

  for (int i = 1; i < argc; ++i) {
    const std::string opt = argv[i];
    if (opt == "--help" || opt == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (opt == "--no-seams") {
      options_seen.push_back(opt);
      layout.across_seams = false;
      continue;
    }
    if (opt == "--sequence") {
      options_seen.push_back(opt);
      sequence = true;
      continue;
    }
    if (opt.rfind("--", 0) != 0) die("unexpected argument '" + opt + "' (see --help)");
    options_seen.push_back(opt);
    if (i + 1 >= argc) die(opt + " needs a value (see --help)");
    const char* val = argv[++i];
    if (opt == "--out") out_dir = val;
    else if (opt == "--frames") frames = parse_int(opt, val, 1, 1000000);
    else if (opt == "--width") {
      layout.width = static_cast<int>(parse_int(opt, val, 8, 32768));
      size_asked = true;
    } else if (opt == "--height") {
      layout.height = static_cast<int>(parse_int(opt, val, 8, 32768));
      size_asked = true;
    }
    else if (opt == "--robots") layout.robots = static_cast<int>(parse_int(opt, val, 0, 100000));
    else if (opt == "--radius") layout.radius_px = parse_double(opt, val, 2, 1000);
    else if (opt == "--bayer") {
      if (mrt_bayer_parse(val, &bayer) != MRT_SUCCESS)
        die(std::string("--bayer: unknown pattern '") + val + "' (use GRBG, RGGB, BGGR or GBRG)");
    } else if (opt == "--blue-fraction") layout.blue_fraction = parse_double(opt, val, 0, 1);
    else if (opt == "--touching") layout.touching_fraction = parse_double(opt, val, 0, 1);
    else if (opt == "--distractors") {
      layout.distractors = static_cast<int>(parse_int(opt, val, 0, 10000));
      distractors_asked = true;
    }
    else if (opt == "--noise") optics.noise_sigma = parse_double(opt, val, 0, 255);
    else if (opt == "--blur") optics.blur_sigma = parse_double(opt, val, 0, 50);
    else if (opt == "--optics") {
      if (!mrt::render::apply_optics_preset(val, optics))
        die(std::string("--optics: unknown preset '") + val + "' (use ideal, moderate or harsh)");
    } else if (opt == "--distortion") optics.distortion = parse_camera_range(opt, val, 0, 0.15);
    else if (opt == "--radius-scale") optics.radius_scale = parse_camera_range(opt, val, 0.25, 4);
    else if (opt == "--tilt") optics.tilt_deg = parse_double(opt, val, 0, 60);
    else if (opt == "--motion-blur") {
      optics.motion_blur_px = parse_double(opt, val, 0, 200);
      layout_motion_asked = true;
    } else if (opt == "--motion-fraction") {
      optics.motion_fraction = parse_double(opt, val, 0, 1);
      layout_motion_asked = true;
    }
    else if (opt == "--cables") optics.cable_fraction = parse_double(opt, val, 0, 1);
    else if (opt == "--cable-width") optics.cable_width_px = parse_double(opt, val, 0.5, 100);
    else if (opt == "--glints") optics.glint_fraction = parse_double(opt, val, 0, 1);
    else if (opt == "--exposure") optics.exposure = parse_camera_range(opt, val, 0, 16);
    else if (opt == "--white-balance") {
      const double f = parse_double(opt, val, 0, 0.9);
      for (mrt::render::CameraRange& c : optics.white_balance) c = mrt::render::drawn_from(1 - f, 1 + f);
    } else if (opt == "--white-balance-gains") {
      const std::vector<double> g = parse_list(opt, val, 0, 4);
      if (g.size() != 12)
        die("--white-balance-gains wants 12 comma-separated numbers (R,G,B of cameras TL,TR,BL,BR)");
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 4; ++k)
          optics.white_balance[c].lo[k] = optics.white_balance[c].hi[k] = g[3 * k + c];
    } else if (opt == "--light") imaging.light_gradient = parse_double(opt, val, 0, 0.99);
    else if (opt == "--gain") {
      double g[4];
      char tail = 0;
      if (std::sscanf(val, "%lf,%lf,%lf,%lf%c", &g[0], &g[1], &g[2], &g[3], &tail) != 4)
        die(std::string("--gain wants four comma-separated numbers, got '") + val + "'");
      for (int k = 0; k < 4; ++k) {
        if (!(g[k] >= 0 && g[k] <= 16)) die("--gain values must be 0..16");
        imaging.camera_gain[k] = g[k];
      }
    } else if (opt == "--seed") seed = parse_seed(val);
    else if (opt == "--from-truth") from_truth = val;
    else if (opt == "--fps" || opt == "--max-speed" || opt == "--max-turn" || opt == "--max-accel" ||
             opt == "--exposure-ms" || opt == "--misprint-fraction" || opt == "--hide-fraction" ||
             opt == "--hide-robot") {
      if (sequence_option.empty()) sequence_option = opt;
      if (opt == "--fps") seq_spec.fps = parse_double(opt, val, 0.1, 10000);
      else if (opt == "--max-speed") seq_spec.max_speed_px_s = parse_double(opt, val, 0.001, 100000);
      else if (opt == "--max-turn") seq_spec.max_turn_rad_s = parse_double(opt, val, 0, 100);
      else if (opt == "--max-accel") seq_spec.max_accel_px_s2 = parse_double(opt, val, 0, 1e6);
      else if (opt == "--exposure-ms") seq_spec.exposure_ms = parse_double(opt, val, 0, 1000);
      else if (opt == "--misprint-fraction") seq_spec.misprint_fraction = parse_double(opt, val, 0, 1);
      else if (opt == "--hide-fraction") seq_spec.hide_fraction = parse_double(opt, val, 0, 1);
      else {
        mrt::render::HiddenSpan span;
        std::string why;
        if (!mrt::render::parse_hidden_span(val, span, why)) die("--hide-robot " + why);
        seq_spec.hidden_spans.push_back(span);
      }
    } else if (opt == "--rig-cameras" || opt == "--rig" || opt == "--field-mm" || opt == "--overlap-mm" ||
               opt == "--tilt-deg" || opt == "--k1" || opt == "--k2" || opt == "--camera-height-mm" ||
               opt == "--marker-height-mm" || opt == "--marker-radius-mm" || opt == "--chessboard" ||
               opt == "--square-mm" || opt == "--board-poses") {
      if (rig_option.empty() && opt != "--rig-cameras" && opt != "--rig") rig_option = opt;
      mrt::render::RigSpec& rig = rig_set.rig;
      // "AxB": two numbers, each in lo..hi.
      auto pair = [&](double lo, double hi, double& a, double& b) {
        const std::string v = val;
        const size_t x = v.find('x');
        if (x == std::string::npos) die(opt + " wants AxB (e.g. 2x2), got '" + v + "'");
        a = parse_double(opt, v.substr(0, x).c_str(), lo, hi);
        b = parse_double(opt, v.substr(x + 1).c_str(), lo, hi);
      };
      double a = 0, b = 0;
      if (opt == "--rig-cameras") {
        pair(1, 16, a, b);
        if (a != std::floor(a) || b != std::floor(b) || a * b > 16) die("--rig-cameras wants CxR whole, at most 16 cameras");
        rig.cols = static_cast<int>(a);
        rig.rows = static_cast<int>(b);
        rig_cameras_asked = true;
      } else if (opt == "--rig") rig_file = val;
      else if (opt == "--field-mm") pair(100, 1e6, rig.field_x_mm, rig.field_y_mm);
      else if (opt == "--overlap-mm") rig.overlap_mm = parse_double(opt, val, 0, 1e6);
      else if (opt == "--tilt-deg") rig.tilt_deg = parse_double(opt, val, 0, 30);
      else if (opt == "--k1") rig.k1 = parse_double(opt, val, -0.5, 0.5);
      else if (opt == "--k2") rig.k2 = parse_double(opt, val, -0.5, 0.5);
      else if (opt == "--camera-height-mm") rig.camera_height_mm = parse_double(opt, val, 100, 1e5);
      else if (opt == "--marker-height-mm") rig.marker_height_mm = parse_double(opt, val, 0, 1e4);
      else if (opt == "--marker-radius-mm") rig.marker_radius_mm = parse_double(opt, val, 1, 1000);
      else if (opt == "--chessboard") {
        pair(2, 64, a, b);
        if (a != std::floor(a) || b != std::floor(b)) die("--chessboard wants whole CxR inner corners");
        rig_set.board.cols = static_cast<int>(a);
        rig_set.board.rows = static_cast<int>(b);
        board_asked = true;
      } else if (opt == "--square-mm") rig_set.board.square_mm = parse_double(opt, val, 1, 1000);
      else rig_set.board_poses = static_cast<int>(parse_int(opt, val, 1, 1000));
    } else die("unknown option '" + opt + "' (see --help)");
  }
  if (out_dir.empty()) die("--out DIR is required (see --help)");
  if (!sequence && !sequence_option.empty()) die(sequence_option + " needs --sequence (see --help)");
  if (sequence && !from_truth.empty()) die("--from-truth and --sequence do not go together");
  const bool rig_mode = rig_cameras_asked || !rig_file.empty();
  if (!rig_mode && !rig_option.empty()) die(rig_option + " needs --rig-cameras or --rig (see --help)");
  if (rig_mode) {
    if (rig_cameras_asked && !rig_file.empty()) die("--rig-cameras and --rig do not go together");
    if (sequence || !from_truth.empty()) die("--rig-cameras/--rig render single field scenes: no --sequence or --from-truth");
    // What a rig run takes besides its own options; anything else would be ignored.
    const std::vector<std::string> taken = {"--out", "--frames", "--width", "--height", "--robots", "--bayer",
                                            "--noise", "--blur", "--seed"};
    for (const std::string& o : options_seen) {
      const bool rig_own = o == "--rig-cameras" || o == "--rig" || o == "--field-mm" || o == "--overlap-mm" ||
                           o == "--tilt-deg" || o == "--k1" || o == "--k2" || o == "--camera-height-mm" ||
                           o == "--marker-height-mm" || o == "--marker-radius-mm" || o == "--chessboard" ||
                           o == "--square-mm" || o == "--board-poses";
      if (!rig_own && std::find(taken.begin(), taken.end(), o) == taken.end())
        die(o + " does not apply to --rig-cameras/--rig (see --help)");
      if ((o == "--square-mm" || o == "--board-poses") && !board_asked) die(o + " needs --chessboard");
    }
    if (!rig_file.empty())
      for (const std::string& o : options_seen)
        if (o == "--overlap-mm" || o == "--tilt-deg" || o == "--k1" || o == "--k2" || o == "--camera-height-mm" ||
            o == "--marker-height-mm" || o == "--marker-radius-mm" || o == "--width" || o == "--height")
          die(o + " makes a rig: it does not go with --rig FILE, whose cameras are rendered as they are");
    if (board_asked && rig_set.board_poses == 0) rig_set.board_poses = 12;
    std::string err;
    if (!rig_file.empty()) {
      mrt::tools::RigCalibration rig;
      if (!mrt::tools::read_rig_file(rig_file, rig, err)) die(err);
      rig_set.calibration = rig;
    }
    if (size_asked) {
      rig_set.rig.width = layout.width;
      rig_set.rig.height = layout.height;
    }
    rig_set.robots = layout.robots;
    rig_set.frames = frames;
    rig_set.seed = seed;
    rig_set.rig.seed = seed;
    rig_set.sensor.bayer = bayer;
    rig_set.sensor.noise_sigma = optics.noise_sigma;
    rig_set.sensor.blur_sigma = optics.blur_sigma;
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec) die(out_dir + ": cannot create folder: " + ec.message());
    try {
      std::fprintf(stderr, "mrt-render: %s\n", mrt::render::write_rig_set(rig_set, out_dir).c_str());
    } catch (const std::exception& e) {
      die(e.what());
    }
    return 0;
  }
  if (sequence && layout_motion_asked)
    die("--sequence blurs markers along their velocity: use --exposure-ms, not --motion-blur or --motion-fraction");
  if (sequence) optics.motion_blur_px = 0;  // a preset's random smear: the velocity's takes its place
  // Robots would drive over them, with the floor right at the ring where a
  // robot's body would hide it; asked for, they are there.
  if (sequence && !distractors_asked) layout.distractors = 0;
  mrt::render::apply_optics(optics, seed, layout, imaging);

  mrt::tools::Truth base_truth;
  std::string err;
  if (!from_truth.empty() && !mrt::tools::read_truth(from_truth, base_truth, err)) die(err);

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) die(out_dir + ": cannot create folder: " + ec.message());

  if (sequence) {
    for (int k = 0; k < 4; ++k)
      if (layout.distortion[k] != 0 || layout.radius_scale[k] != 1)
        die("--sequence takes no lens distortion or radius scales (robots cross the seams, where a lens "
            "would show them twice, and touch at one R): --optics moderate and harsh set them; add "
            "--distortion 0 --radius-scale 1 after --optics");
    seq_spec.frames = frames;
    seq_spec.seed = seed;
    try {
      const mrt::render::Sequence seq = mrt::render::make_sequence(seq_spec, layout, imaging, bayer);
      for (long f = 0; f < frames; ++f) {
        const mrt::render::RenderedFrame frame = mrt::render::render_scene(mrt::render::sequence_frame_scene(seq, f));
        char name[32];
        std::snprintf(name, sizeof name, "%06ld", f);
        const std::string stem = (std::filesystem::path(out_dir) / name).string();
        if (!mrt::tools::write_pgm(stem + ".pgm", frame.mosaic.data(), frame.width, frame.height,
                                   static_cast<size_t>(frame.width), err) ||
            !mrt::tools::write_truth(stem + ".json", mrt::render::sequence_frame_truth(seq, f), err))
          die(err);
      }
      long bounces = 0, convoys = 0;
      for (const auto& e : seq.motion.events) {
        bounces += e.kind == mrt::render::MotionEvent::WallBounce || e.kind == mrt::render::MotionEvent::RobotBounce;
        convoys += e.kind == mrt::render::MotionEvent::ConvoyFormed;
      }
      long convoy_frames = 0;
      for (const auto& c : seq.motion.convoys) convoy_frames += !c.empty();
      std::fprintf(stderr,
                   "mrt-render: %ld frames of %zu robots: %ld bounces, %ld convoys formed on the way, "
                   "touching pairs in %ld frames, %ld markers hidden, %ld misprinted\n",
                   frames, seq.robots.size(), bounces, convoys, convoy_frames, seq.faults.hidden_slots,
                   seq.faults.misprinted_slots);
    } catch (const std::exception& e) {
      die(e.what());
    }
    return 0;
  }

  try {
    for (long f = 0; f < frames; ++f) {
      // Frame seeds are spread apart so neighbouring --seed values don't
      // share frames.
      const uint64_t frame_seed = seed * 1000003ull + static_cast<uint64_t>(f);
      mrt::render::SceneSpec scene;
      layout.seed = frame_seed;
      if (!from_truth.empty()) {
        scene = mrt::render::scene_from_truth(base_truth);
      } else {
        scene = mrt::render::random_scene(layout);
        scene.bayer = bayer;
      }
      mrt::render::copy_imaging(imaging, scene);
      // random_scene adds them itself; cables and glints follow the radius
      // scales, which the truth's scene has only now.
      if (!from_truth.empty()) mrt::render::add_robot_imperfections(layout, scene);
      scene.seed = frame_seed;

      const mrt::render::RenderedFrame frame = mrt::render::render_scene(scene);
      char name[32];
      std::snprintf(name, sizeof name, "%06ld", f);
      const std::string stem = (std::filesystem::path(out_dir) / name).string();
      if (!mrt::tools::write_pgm(stem + ".pgm", frame.mosaic.data(), frame.width, frame.height,
                                 static_cast<size_t>(frame.width), err) ||
          !mrt::tools::write_truth(stem + ".json", mrt::render::truth_from_scene(scene), err))
        die(err);
    }
  } catch (const std::exception& e) {
    die(e.what());
  }
  return 0;
}

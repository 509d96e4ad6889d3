// mrt-render: writes synthetic Bayer frames and their ground truth in the
// shared/MARKER.md format (DIR/000000.pgm + DIR/000000.json, ...).
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>

#include "marker_renderer.hpp"
#include "pgm_io.hpp"
#include "scene_truth.hpp"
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
    "  --noise S            sensor noise sigma, 8-bit levels (default 3)\n"
    "  --blur S             optics blur sigma, px (default 0.7)\n"
    "  --light G            lighting variation +-G, 0..1 (default 0.15)\n"
    "  --gain g0,g1,g2,g3   per-camera gain, cameras TL,TR,BL,BR (default 1,1,1,1)\n"
    "  --seed S             random seed (default 1); frame i uses S and i\n"
    "  --from-truth FILE    render the robots of an existing truth file\n"
    "                       (its size, pattern and radius; no distractors)\n"
    "  --help               this text\n";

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
  mrt_bayer bayer = MRT_BAYER_GRBG;
  uint64_t seed = 1;

  for (int i = 1; i < argc; ++i) {
    const std::string opt = argv[i];
    if (opt == "--help" || opt == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (opt == "--no-seams") {
      layout.across_seams = false;
      continue;
    }
    if (opt.rfind("--", 0) != 0) die("unexpected argument '" + opt + "' (see --help)");
    if (i + 1 >= argc) die(opt + " needs a value (see --help)");
    const char* val = argv[++i];
    if (opt == "--out") out_dir = val;
    else if (opt == "--frames") frames = parse_int(opt, val, 1, 1000000);
    else if (opt == "--width") layout.width = static_cast<int>(parse_int(opt, val, 8, 32768));
    else if (opt == "--height") layout.height = static_cast<int>(parse_int(opt, val, 8, 32768));
    else if (opt == "--robots") layout.robots = static_cast<int>(parse_int(opt, val, 0, 100000));
    else if (opt == "--radius") layout.radius_px = parse_double(opt, val, 2, 1000);
    else if (opt == "--bayer") {
      if (mrt_bayer_parse(val, &bayer) != MRT_SUCCESS)
        die(std::string("--bayer: unknown pattern '") + val + "' (use GRBG, RGGB, BGGR or GBRG)");
    } else if (opt == "--blue-fraction") layout.blue_fraction = parse_double(opt, val, 0, 1);
    else if (opt == "--touching") layout.touching_fraction = parse_double(opt, val, 0, 1);
    else if (opt == "--distractors") layout.distractors = static_cast<int>(parse_int(opt, val, 0, 10000));
    else if (opt == "--noise") imaging.noise_sigma = parse_double(opt, val, 0, 255);
    else if (opt == "--blur") imaging.blur_sigma = parse_double(opt, val, 0, 50);
    else if (opt == "--light") imaging.light_gradient = parse_double(opt, val, 0, 0.99);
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
    else die("unknown option '" + opt + "' (see --help)");
  }
  if (out_dir.empty()) die("--out DIR is required (see --help)");

  mrt::tools::Truth base_truth;
  std::string err;
  if (!from_truth.empty() && !mrt::tools::read_truth(from_truth, base_truth, err)) die(err);

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) die(out_dir + ": cannot create folder: " + ec.message());

  try {
    for (long f = 0; f < frames; ++f) {
      // Frame seeds are spread apart so neighbouring --seed values don't
      // share frames.
      const uint64_t frame_seed = seed * 1000003ull + static_cast<uint64_t>(f);
      mrt::render::SceneSpec scene;
      if (!from_truth.empty()) {
        scene = mrt::render::scene_from_truth(base_truth);
      } else {
        layout.seed = frame_seed;
        scene = mrt::render::random_scene(layout);
        scene.bayer = bayer;
      }
      scene.noise_sigma = imaging.noise_sigma;
      scene.blur_sigma = imaging.blur_sigma;
      scene.light_gradient = imaging.light_gradient;
      for (int k = 0; k < 4; ++k) scene.camera_gain[k] = imaging.camera_gain[k];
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

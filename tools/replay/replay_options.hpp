// Command line of mrt-replay: what to read, how to track, where to write.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mrt/mrt.h"
#include "option_table.hpp"
#include "tracker_options.hpp"
#if MRT_REPLAY_PUBLISH
#include "publish_options.hpp"
#endif

namespace mrt::replay {

struct CropRect {
  int x = 0, y = 0, width = 0, height = 0;
};

struct ReplayOptions {
  std::vector<std::string> inputs;
  bool tiles = false;   // four per-camera inputs, tiled 2 x 2 (one per rig camera with calibration)
  std::string calibration;  // --calibration: the rig file; poses mapped to the field
  tools::TrackerOptions tracker;  // mrt_params and --device, as mrt-live takes them
  int inflight = 2;     // frames tracked at once, one tracker each
  std::string output;   // "" = stdout
  bool csv = false;
  std::string overlay;  // folder of PNGs, or a .mkv/.avi video
  std::optional<CropRect> overlay_crop;
  bool explain = false;  // the overlay also draws every rejected cluster and why
  std::string truth_dir;
  std::string truth_json;
  bool quiet = false;
  bool track = false;            // --track: the filter's tracks on every line
  double fps = 30;               // --fps: frame rate the frames were taken at
  mrt_filter_params filter{};    // mrt_filter_params_default() (--track)
#if MRT_REPLAY_PUBLISH
  publish::PublishOptions publish;  // --publish*: SSL-Vision packets per frame
#endif
};

using ParseOutcome = tools::ParseOutcome;

struct ParseResult {
  ParseOutcome outcome = ParseOutcome::kError;
  ReplayOptions options;
  std::string error;  // one line, set when outcome == kError
};

// args excludes the program name. Accepts "--opt VALUE" and "--opt=VALUE";
// "--" ends the options.
ParseResult parse_replay_options(const std::vector<std::string>& args);

// The --help text, with the library's defaults read from mrt_params_default.
std::string replay_help_text();

}  // namespace mrt::replay

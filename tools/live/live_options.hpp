// Command line of mrt-live: which cameras, how to set them up, how to track
// and where the poses go.
#pragma once

#include <string>
#include <vector>

#include "mrt/mrt.h"
#include "option_table.hpp"
#include "tracker_options.hpp"
#if MRT_LIVE_PUBLISH
#include "publish_options.hpp"
#endif

namespace mrt::live {

struct CameraSettings {
  std::string pixel_format = "BayerGR8";  // BayerGR8, BayerRG8, BayerBG8 or BayerGB8
  int width = 0, height = 0;              // region; 0 = the camera's maximum
  int x_offset = 0, y_offset = 0;
  // Free running at `frequency` (0: the camera's rate), one frame per
  // software trigger that mrt-live sends every camera at once `frequency`
  // times a second, or one per pulse on a hardware line (trigger_source).
  enum class Trigger { kFreeRunning, kSoftware, kHardware };
  Trigger trigger = Trigger::kFreeRunning;
  std::string trigger_source;  // kHardware: as the user wrote it (line1); matched to the camera's names
  double frequency = 0;       // frames/s: the camera's rate, or the software trigger's
  double exposure_us = -1;    // < 0: leave
  double gain = -1;           // < 0: leave
  int packet_size = 0;        // bytes; 0 = negotiate the largest that gets through
  int packet_delay_ns = -1;   // < 0: leave
  int socket_buffer_bytes = 0;  // 0 = aravis' automatic size
  bool packet_resend = true;
  int buffers = 16;           // aravis buffer pool per camera
};

struct LiveOptions {
  std::vector<std::string> cameras;  // IP address, serial number or aravis device ID
  int columns = 2, rows = 2;         // --layout CxR
  bool layout_given = false;
  CameraSettings camera;
  double tolerance_ms = -1;          // < 0: from the measured frame period (MatchTiming)
  // Timestamps to match: the cameras' own clocks when every camera offers
  // IEEE 1588 (PTP, enabled at open) under kAuto, else host arrival.
  enum class MatchClock { kAuto, kHost, kCamera };
  MatchClock match_clock = MatchClock::kAuto;
  double lost_after_s = 2.0;         // a camera silent this long is reported and reopened
  double duration_s = 0;             // 0 = until Ctrl-C
  std::string record_dir;
  std::string calibration;           // --calibration RIG: cameras in the rig's order, field poses
  std::string output;                // "" = stdout
  tools::TrackerOptions tracker;     // mrt_params and --device, as mrt-replay takes them
  bool quiet = false;                // no status lines
  int keep_awake = -1;               // --keep-awake: spinning idle threads; < 0: one per CPU
  bool track = false;                // --track: the filter's tracks on every line, timed by capture
  mrt_filter_params filter{};        // mrt_filter_params_default() (--track)
#if MRT_LIVE_PUBLISH
  mrt::publish::PublishOptions publish;
#endif
};

using ParseOutcome = tools::ParseOutcome;

struct ParseResult {
  ParseOutcome outcome = ParseOutcome::kError;
  LiveOptions options;
  std::string error;
};

ParseResult parse_live_options(const std::vector<std::string>& args);
std::string live_help_text();

// BayerGR8 -> GRBG and so on; false for a format mrt cannot track.
bool bayer_of_pixel_format(const std::string& pixel_format, mrt_bayer& out);

}  // namespace mrt::live

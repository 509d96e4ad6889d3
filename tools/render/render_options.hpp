// mrt-render's command line: single frames, sequences (--sequence) and
// calibrated rigs (--rig-cameras, --rig), and the checks of which options go
// together, before anything is rendered or read.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mrt/mrt.h"
#include "optics_spec.hpp"
#include "option_table.hpp"
#include "rig_set_writer.hpp"
#include "scene_layout.hpp"
#include "sequence_spec.hpp"

namespace mrt::render {

struct RenderOptions {
  std::string out_dir, from_truth;
  long frames = 1;
  LayoutSpec layout;
  SceneSpec imaging;  // imaging fields only; the layout fills the rest
  OpticsSpec optics;
  mrt_bayer bayer = MRT_BAYER_GRBG;
  uint64_t seed = 1;
  bool sequence = false;
  SequenceSpec seq_spec;
  RigSetSpec rig_set;
  std::string rig_file;
  // --rig-cameras as given (whole and at most 16 cameras is checked after the parse).
  double rig_cols_asked = 0, rig_rows_asked = 0;
  std::string rig_cameras_text;
  bool size_asked = false, board_asked = false, layout_motion_asked = false, distractors_asked = false;
  std::vector<std::string> options_seen;  // each option given, by its main name, in order

  bool rig_mode() const { return !rig_cameras_text.empty() || !rig_file.empty(); }
};

// args excludes the program name. kRun only when the options go together
// (sequence-only options with --sequence, rig options with a rig, ...);
// kError with one line in `error`.
tools::ParseOutcome parse_render_options(const std::vector<std::string>& args, RenderOptions& out,
                                         std::string& error);
std::string render_help_text();

}  // namespace mrt::render

// What a rendered sequence asks for: how robots drive (sequence_motion.hpp),
// how long the shutter is open, and which faults are injected
// (sequence_faults.hpp). Every threshold of the motion model is named here
// once; mrt-render --sequence sets the ones it has options for.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mrt::render {

// One robot hidden (not drawn, as if occluded) over frames from..to,
// both included. The robot is named by its truth ID (0..63 red, 64..127 blue).
struct HiddenSpan {
  int id = 0;
  long from = 0, to = 0;
};

struct SequenceSpec {
  double fps = 30;
  long frames = 30;

  // Robots drive forward (their heading is their direction of travel) at a
  // speed kept in [min_speed_share * max_speed, max_speed]: they never stop,
  // so the heading is always defined, as in shared/testdata/seq16.
  double max_speed_px_s = 340;
  double min_speed_share = 0.3;
  double max_turn_rad_s = 1.5;    // turn rate omega of a turning segment, either way
  double max_accel_px_s2 = 400;   // speed change of an accelerating segment, either way
  // The motion program: segments of seed-drawn length, each with its own
  // constant turn rate and acceleration; a share of them driven at constant
  // velocity (no turn, no acceleration).
  double segment_s_min = 0.3, segment_s_max = 1.5;
  double straight_share = 1.0 / 3.0;

  // Touching pairs (LayoutSpec::touching_fraction asks how many): two robots
  // drive in convoy, straight and at one velocity, their centres 2.0..2.1 R
  // apart at the start, or at contact (2 R) where a convoy forms when two
  // robots meet. A convoy lasts a seed-drawn time, then the two turn apart;
  // it also ends when either robot meets a wall or a third robot. A robot
  // joins no new convoy for convoy_cooldown_s after one ends.
  double convoy_s_min = 0.5, convoy_s_max = 1.5;
  double convoy_cooldown_s = 1.0;
  // The turn rate with which the two robots of a convoy part, over max_turn.
  double parting_turn_share = 0.75;

  // Motion blur: each marker smeared over velocity * exposure, centred on
  // its mid-exposure pose (the frame's time); 0 = no blur.
  double exposure_ms = 0;

  // Faults, on exact shares of all the sequence's (frame, robot) slots,
  // drawn from the seed: markers hidden, and markers printed with one wrong
  // barcode cell (another ID; one no robot of the run wears where a cell
  // gives one). Hidden spans come first; misprints go to shown markers.
  double hide_fraction = 0;
  double misprint_fraction = 0;
  std::vector<HiddenSpan> hidden_spans;

  // Integration: substeps per frame (velocities held over a substep, contacts
  // found exactly within it), and a bound on contacts resolved in one substep.
  int substeps_per_frame = 32;
  int max_contacts_per_substep_per_robot = 64;

  uint64_t seed = 1;
};

// Throws std::invalid_argument naming the bad field.
void validate_sequence(const SequenceSpec& spec);

// Throws std::invalid_argument("sequence: " + why): the one form of a bad
// sequence or start, for validate_sequence and the motion's own checks.
[[noreturn]] void bad_sequence(const std::string& why);

// "ID:FROM:TO" (--hide-robot) -> span; false with `error` set when malformed.
bool parse_hidden_span(const std::string& text, HiddenSpan& out, std::string& error);

}  // namespace mrt::render

// Which markers of a sequence are hidden or misprinted in which frame
// (SequenceSpec's faults): exact shares of the (frame, robot) slots, drawn
// from the seed, with the hidden spans asked for by robot.
#pragma once

#include <vector>

#include "sequence_spec.hpp"

namespace mrt::render {

struct FaultPlan {
  // [frame][robot]: not drawn at all, and the barcode drawn (-1: its own).
  std::vector<std::vector<bool>> hidden;
  std::vector<std::vector<int>> printed_id;
  long hidden_slots = 0, misprinted_slots = 0;
};

// `truth_ids` are the robots' truth IDs in scene order (0..63 red, 64..127
// blue). A misprint flips one barcode cell (printed_id is the 6-bit code
// drawn): a cell whose flip gives a code no robot of that ring colour wears,
// where there is one, else any cell. Throws std::invalid_argument for a bad
// spec or a hidden span naming an ID no robot has.
FaultPlan plan_faults(const SequenceSpec& spec, const std::vector<int>& truth_ids);

}  // namespace mrt::render

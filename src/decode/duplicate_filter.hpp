// Two decoded poses closer than 0.5 R are one robot seen twice (e.g. a
// cluster split in two): only the more confident one is kept.
#ifndef MRT_DECODE_DUPLICATE_FILTER_HPP
#define MRT_DECODE_DUPLICATE_FILTER_HPP

#include <vector>

#include "decode/pose_decoder.hpp"

namespace mrt {
namespace decode {

// Removes duplicates in place; survivors keep their relative order. Ties in
// confidence go to the pose earlier in the vector, so the result is
// deterministic for a deterministic input order. Poses with a non-finite
// position are dropped.
// The poses removed are appended to `removed` when it is given.
void remove_duplicates(std::vector<DecodedPose>& poses, float radius_px,
                       std::vector<DecodedPose>* removed = nullptr);

// One ID on two robots: at least one was misread. The one whose ID has
// kConflictEvidenceRatio times the evidence of every other keeps it; the
// others, or all where none stands out so, become MRT_ID_UNKNOWN. Returns
// how many poses lost their ID. Measured on the robustness table's sets
// (16 frames of 64 robots; cables, glints, motion, the moderate mix): of 96
// conflicts between two robots, the one with the most evidence was right in
// all but two, and those two held 1.03 and 1.40 times the other's; at 2 x,
// 84 right ones keep their ID (4 x: 74) and no wrong one does.
constexpr float kConflictEvidenceRatio = 2.0f;
int resolve_id_conflicts(std::vector<DecodedPose>& poses);

}  // namespace decode
}  // namespace mrt

#endif

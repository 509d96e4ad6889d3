// IDs by elimination: where each ID is on one robot at most (unique_ids),
// a robot whose cells narrowed its ID to a few, all but one of which other
// robots of the frame hold, carries that one. A cable over one cell leaves
// two IDs; when the other is read surely on another robot, the cell is
// known after all.
#ifndef MRT_DECODE_ID_ELIMINATION_HPP
#define MRT_DECODE_ID_ELIMINATION_HPP

#include <vector>

#include "decode/pose_decoder.hpp"

namespace mrt {
namespace decode {

// For each pose of unknown ID with alternatives: the best-fitting ID no
// other pose holds (nor the one a conflict took from it) is given to it
// when it fits about as well as the read's best (behind it by less than
// th.elimination_max_behind times the read's needed evidence;
// th.elimination_max_behind_after_conflict where a conflict gave its read
// ID to another robot), every other free ID fits behind it by
// th.elimination_evidence_factor times that evidence, and no other pose is
// given the same ID in that round. Rounds repeat while IDs are given (an ID
// given rules it out for the rest). Poses given an ID keep their
// confidence (which counts the ID as unread) and get the evidence against
// the free IDs as id_evidence. Where the rounds stop, robots narrowed
// alike may still leave one another one ID each: two robots that are 7 or
// 9 leave 11 to a third that may be 7, 9 or 11. So each unknown robot is
// taken to be one of the free IDs its cells do not rule out (within
// elimination_evidence_factor times its needed evidence of the ID it may
// be given), no two the same; a robot that is the same ID in every such
// assignment (a bipartite matching) is given it, under the same limit on
// how far behind its best it may fit. Nothing is given so where no such
// assignment exists: some robot's true ID is not among its own. Returns
// how many poses got an ID this way. Call after resolve_id_conflicts.
int assign_ids_by_elimination(std::vector<DecodedPose>& poses, const DecodeThresholds& th);

}  // namespace decode
}  // namespace mrt

#endif

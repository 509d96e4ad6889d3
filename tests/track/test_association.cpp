// The association on its own (src/track/association.*): pairs alone in
// their gates taken as they are, competing groups solved exactly, and the
// track's shared cost (its log determinant) added to competing pairs only.
#include <cstdint>
#include <vector>

#include <catch2/catch.hpp>

#include "track/association.hpp"

using mrt::track::Association;
using mrt::track::GatedPair;

namespace {

struct Assigned {
  std::vector<int> pose_of_track, track_of_pose;
  std::vector<uint32_t> asked;  // the tracks track_cost was asked for
};

Assigned assign(uint32_t tracks, uint32_t poses, std::vector<GatedPair> pairs, std::vector<double> shared = {}) {
  Assigned a;
  Association association;
  shared.resize(tracks, 0.0);
  association.assign(
      tracks, poses, pairs,
      [&](uint32_t t) {
        a.asked.push_back(t);
        return shared[t];
      },
      a.pose_of_track, a.track_of_pose);
  return a;
}

}  // namespace

TEST_CASE("association: lone pairs are taken, competing ones solved together, unpaired left out") {
  // Track 0 - pose 2 alone; tracks 1, 2 and poses 0, 1 compete, where the
  // greedy cheapest pair (1-0, cost 1) would leave track 2 with nothing
  // but pose 0: the exact answer takes 1-1 and 2-0 (3 + 2 < 1 + miss).
  // Track 3 gates nothing; pose 3 is in no gate.
  const Assigned a = assign(4, 4, {{0, 2, 5.0}, {1, 0, 1.0}, {1, 1, 3.0}, {2, 0, 2.0}});
  CHECK(a.pose_of_track == std::vector<int>{2, 1, 0, -1});
  CHECK(a.track_of_pose == std::vector<int>{2, 1, 0, -1});
  // The shared cost is asked only for the competing pairs' tracks.
  for (uint32_t t : a.asked) CHECK((t == 1 || t == 2));
  CHECK(!a.asked.empty());
}

TEST_CASE("association: the track's shared cost decides between competing tracks") {
  // Two tracks want one pose at the same own cost; track 0's shared cost
  // (a wider prediction's larger log determinant) is higher, so track 1
  // takes it. With the shared costs swapped, track 0 does.
  const std::vector<GatedPair> pairs = {{0, 0, 1.0}, {1, 0, 1.0}};
  Assigned a = assign(2, 1, pairs, {2.0, -1.0});
  CHECK(a.pose_of_track == std::vector<int>{-1, 0});
  a = assign(2, 1, pairs, {-1.0, 2.0});
  CHECK(a.pose_of_track == std::vector<int>{0, -1});
  // A lone pair takes its pose whatever its costs.
  a = assign(1, 1, {{0, 0, 1e5}}, {1e5});
  CHECK(a.pose_of_track == std::vector<int>{0});
  CHECK(a.asked.empty());
}

// assign_ids_by_elimination (src/decode/id_elimination.hpp): an ID the
// cells left to a few is given only where every other close one is held,
// the one given fits about as well as the read's best (or, where another
// robot holds the read's ID surely, nearly as well as the read's next), and
// no other robot is left with it.
#include <catch2/catch.hpp>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <utility>
#include <vector>

#include "decode/duplicate_filter.hpp"
#include "decode/id_elimination.hpp"

using mrt::decode::DecodedPose;
using mrt::decode::DecodeThresholds;
using mrt::decode::IdCandidate;
using mrt::decode::assign_ids_by_elimination;
using mrt::decode::resolve_id_conflicts;

namespace {

DecodedPose sure(int id) {
  DecodedPose p;
  p.id = id;
  p.id_evidence = 500;
  return p;
}

// An unknown ID whose read listed `ids` (id, behind the best) and needs
// `needed`; IDs not listed are `unlisted` behind.
DecodedPose narrowed(std::initializer_list<std::pair<int, double>> ids, double needed = 16,
                     double unlisted = HUGE_VAL) {
  DecodedPose p;
  p.id = MRT_ID_UNKNOWN;
  int k = 0;
  for (const auto& c : ids) p.alternatives.ids[k++] = IdCandidate{c.first, c.second};
  p.alternatives.count = k;
  p.alternatives.needed_evidence = needed;
  p.alternatives.unlisted_behind = unlisted;
  return p;
}

// A read of `id` with `evidence`, whose cells also allowed `ids` (the read
// ID first, behind 0), needing `needed`.
DecodedPose read_as(int id, double evidence, std::initializer_list<std::pair<int, double>> ids, double needed = 16) {
  DecodedPose p = narrowed(ids, needed);
  p.id = id;
  p.id_evidence = static_cast<float>(evidence);
  return p;
}

}  // namespace

TEST_CASE("ID elimination: the one free ID of a close pair is given", "[decode][ids]") {
  const DecodeThresholds th;
  // A cable over one cell: 5 and 7 fit alike; 5 is read surely elsewhere.
  std::vector<DecodedPose> v = {sure(5), narrowed({{5, 0.0}, {7, 0.1}, {13, 200}})};
  CHECK(assign_ids_by_elimination(v, th) == 1);
  CHECK(v[0].id == 5);
  CHECK(v[1].id == 7);
  // Its evidence is against the next free ID, 13.
  CHECK(v[1].id_evidence == Approx(199.9));
  CHECK(v[1].alternatives.count == 0);
}

TEST_CASE("ID elimination: rounds go on as IDs are given", "[decode][ids]") {
  const DecodeThresholds th;
  // 7 is given in the first round, which leaves 9 for the third robot.
  std::vector<DecodedPose> v = {sure(5), narrowed({{5, 0.0}, {7, 0.0}}), narrowed({{7, 0.0}, {9, 1.0}, {11, 300}})};
  CHECK(assign_ids_by_elimination(v, th) == 2);
  CHECK(v[1].id == 7);
  CHECK(v[2].id == 9);
}

TEST_CASE("ID elimination: nothing is given where it would be a guess", "[decode][ids]") {
  const DecodeThresholds th;
  SECTION("two free IDs fit alike") {
    std::vector<DecodedPose> v = {sure(5), narrowed({{5, 0.0}, {7, 0.0}, {13, 0.5}})};
    CHECK(assign_ids_by_elimination(v, th) == 0);
    CHECK(v[1].id == MRT_ID_UNKNOWN);
  }
  SECTION("the next free ID is closer than the factor times the needed evidence") {
    std::vector<DecodedPose> v = {sure(5), narrowed({{5, 0.0}, {7, 0.0}, {13, 0.9 * th.elimination_evidence_factor * 16}})};
    CHECK(assign_ids_by_elimination(v, th) == 0);
  }
  SECTION("the unlisted IDs are too close") {
    std::vector<DecodedPose> v = {sure(5), narrowed({{5, 0.0}, {7, 0.0}}, 16, 20)};
    CHECK(assign_ids_by_elimination(v, th) == 0);
  }
  SECTION("the free ID fits far behind the read's best: the cells were misread") {
    std::vector<DecodedPose> v = {sure(5), narrowed({{5, 0.0}, {7, 0.5 * 16}, {13, 300}})};
    CHECK(assign_ids_by_elimination(v, th) == 0);
    CHECK(v[1].id == MRT_ID_UNKNOWN);
  }
  SECTION("two robots are left with the same ID") {
    std::vector<DecodedPose> v = {sure(5), narrowed({{5, 0.0}, {7, 0.0}}), narrowed({{5, 0.0}, {7, 0.2}})};
    CHECK(assign_ids_by_elimination(v, th) == 0);
    CHECK(v[1].id == MRT_ID_UNKNOWN);
    CHECK(v[2].id == MRT_ID_UNKNOWN);
  }
  SECTION("no heading: the cells were read at a heading that does not hold") {
    std::vector<DecodedPose> v = {sure(5), narrowed({{5, 0.0}, {7, 0.0}})};
    v[1].heading = std::numeric_limits<float>::quiet_NaN();
    CHECK(assign_ids_by_elimination(v, th) == 0);
  }
  SECTION("every close ID is held") {
    std::vector<DecodedPose> v = {sure(5), sure(7), narrowed({{5, 0.0}, {7, 0.0}})};
    CHECK(assign_ids_by_elimination(v, th) == 0);
  }
  SECTION("a read without alternatives") {
    std::vector<DecodedPose> v = {sure(5), narrowed({})};
    CHECK(assign_ids_by_elimination(v, th) == 0);
  }
}

TEST_CASE("ID elimination: a read whose ID another robot holds surely may take its next one", "[decode][ids]") {
  const DecodeThresholds th;
  const double needed = 16;
  // Robot 0 reads 5 with 500; robot 1 read 5 with 100, its next ID 9 at
  // the read's evidence behind, every other far behind.
  SECTION("the next ID within elimination_max_behind_after_conflict") {
    const double behind = 0.9 * th.elimination_max_behind_after_conflict * needed;
    std::vector<DecodedPose> v = {read_as(5, 500, {{5, 0.0}}), read_as(5, behind, {{5, 0.0}, {9, behind}, {12, 300}})};
    CHECK(resolve_id_conflicts(v) == 1);
    REQUIRE(v[1].id == MRT_ID_UNKNOWN);
    CHECK(v[1].lost_id == 5);
    CHECK(assign_ids_by_elimination(v, th) == 1);
    CHECK(v[0].id == 5);
    CHECK(v[1].id == 9);
    CHECK(v[1].id_by_elimination);
    CHECK(v[1].id_evidence == Approx(300 - behind));
  }
  SECTION("the next ID further behind stays unknown") {
    const double behind = 1.1 * th.elimination_max_behind_after_conflict * needed;
    std::vector<DecodedPose> v = {read_as(5, 500, {{5, 0.0}}), read_as(5, behind, {{5, 0.0}, {9, behind}, {12, 300}})};
    CHECK(resolve_id_conflicts(v) == 1);
    CHECK(assign_ids_by_elimination(v, th) == 0);
    CHECK(v[1].id == MRT_ID_UNKNOWN);
  }
  SECTION("a tie: neither holds the ID, neither gets it back or its next one") {
    // One of the two is 5: it must not get it back by chance (the other,
    // without a heading, proposes nothing), and the one that is 5 would
    // take a wrong next ID.
    std::vector<DecodedPose> v = {read_as(5, 40, {{5, 0.0}, {7, 40}, {12, 300}}),
                                  read_as(5, 30, {{5, 0.0}, {8, 30}, {13, 300}})};
    v[1].heading = std::numeric_limits<float>::quiet_NaN();
    CHECK(resolve_id_conflicts(v) == 2);
    CHECK(assign_ids_by_elimination(v, th) == 0);
    CHECK(v[0].id == MRT_ID_UNKNOWN);
    CHECK(v[1].id == MRT_ID_UNKNOWN);
  }
}

TEST_CASE("ID elimination: robots narrowed alike leave one another one ID each", "[decode][ids]") {
  const DecodeThresholds th;
  // Two robots are 7 or 9, both fitting alike: whichever is which, 7 and
  // 9 are theirs, so the third, which fits 7, 9 and 11 alike, is 11.
  std::vector<DecodedPose> v = {narrowed({{7, 0.0}, {9, 0.1}, {30, 300}}), narrowed({{9, 0.0}, {7, 0.2}, {31, 300}}),
                                narrowed({{7, 0.0}, {9, 0.5}, {11, 1.0}, {40, 300}})};
  CHECK(assign_ids_by_elimination(v, th) == 1);
  CHECK(v[0].id == MRT_ID_UNKNOWN);
  CHECK(v[1].id == MRT_ID_UNKNOWN);
  CHECK(v[2].id == 11);
  CHECK(v[2].id_by_elimination);
  // Its evidence: against the free IDs its cells ruled out (40).
  CHECK(v[2].id_evidence == Approx(299));
}

TEST_CASE("ID elimination: no matching, no ID: a robot's true ID is not among its own", "[decode][ids]") {
  const DecodeThresholds th;
  // Three robots that may each be only 7 or 9: one of them was misread,
  // and what the others leave to the fourth says nothing.
  std::vector<DecodedPose> v = {narrowed({{7, 0.0}, {9, 0.1}}), narrowed({{9, 0.0}, {7, 0.2}}),
                                narrowed({{7, 0.0}, {9, 0.3}}), narrowed({{7, 0.0}, {9, 0.5}, {11, 1.0}})};
  CHECK(assign_ids_by_elimination(v, th) == 0);
  for (const DecodedPose& p : v) CHECK(p.id == MRT_ID_UNKNOWN);
}

TEST_CASE("ID elimination: a robot all IDs fit is no constraint", "[decode][ids]") {
  const DecodeThresholds th;
  // The third's cells are hidden (every ID fits alike, the list is
  // full): it may be 7, 9 or any other, so nothing is left to anyone.
  std::vector<DecodedPose> v = {narrowed({{7, 0.0}, {9, 0.1}, {30, 300}}), narrowed({{7, 0.0}, {9, 0.5}, {11, 1.0}, {40, 300}}),
                                narrowed({{1, 0.0}, {2, 0.0}, {3, 0.0}}, 16, 0.0)};
  CHECK(assign_ids_by_elimination(v, th) == 0);
  // Without it, 7 or 9 is the first's, and the second may still be the other.
  v.pop_back();
  CHECK(assign_ids_by_elimination(v, th) == 0);
}

#include <catch2/catch.hpp>

#include <cmath>

#include "decode/duplicate_filter.hpp"

using mrt::decode::DecodedPose;
using mrt::decode::remove_duplicates;

namespace {

DecodedPose pose(float x, float y, int id, float confidence) {
  DecodedPose p;
  p.x = x;
  p.y = y;
  p.id = id;
  p.confidence = confidence;
  return p;
}

}  // namespace

TEST_CASE("duplicates: closer than 0.5 R keeps the more confident pose", "[decode][dup]") {
  std::vector<DecodedPose> v = {pose(100, 100, 3, 0.5f), pose(104, 103, 7, 0.9f),  // 5 px < 6.5
                                pose(200, 100, 1, 0.8f), pose(207, 100, 2, 0.7f),  // 7 px: two robots
                                pose(300, 300, 4, 0.6f)};
  remove_duplicates(v, 13.0f);
  REQUIRE(v.size() == 4);
  CHECK(v[0].id == 7);  // survivors keep their order
  CHECK(v[1].id == 1);
  CHECK(v[2].id == 2);
  CHECK(v[3].id == 4);
}

TEST_CASE("duplicates: chains, ties, empty and bad input", "[decode][dup]") {
  // Three poses 5 px apart: the most confident (middle) one shadows both ends.
  std::vector<DecodedPose> chain = {pose(0, 0, 1, 0.9f), pose(5, 0, 2, 0.95f), pose(10, 0, 3, 0.7f)};
  remove_duplicates(chain, 13.0f);
  REQUIRE(chain.size() == 1);
  CHECK(chain[0].id == 2);
  std::vector<DecodedPose> tie = {pose(50, 50, 1, 0.5f), pose(51, 50, 2, 0.5f)};
  remove_duplicates(tie, 13.0f);
  REQUIRE(tie.size() == 1);
  CHECK(tie[0].id == 1);  // the earlier one wins a tie
  std::vector<DecodedPose> none;
  remove_duplicates(none, 13.0f);
  CHECK(none.empty());
  std::vector<DecodedPose> odd = {pose(std::nanf(""), 0, 1, 0.9f), pose(-5000, -7000, 2, 0.5f),
                                  pose(-5001, -7000, 3, 0.6f)};
  remove_duplicates(odd, 13.0f);
  REQUIRE(odd.size() == 1);
  CHECK(odd[0].id == 3);
  std::vector<DecodedPose> keep = {pose(0, 0, 1, 0.9f), pose(0, 0, 2, 0.5f)};
  remove_duplicates(keep, std::nanf(""));  // no radius: nothing to compare against
  CHECK(keep.size() == 2);
}

TEST_CASE("ID conflicts: one ID on two robots is kept only by a far better fit", "[decode][dup]") {
  using mrt::decode::resolve_id_conflicts;
  auto with_evidence = [](DecodedPose p, float e) {
    p.id_evidence = e;
    return p;
  };
  std::vector<DecodedPose> v = {with_evidence(pose(100, 100, 5, 0.9f), 400),  // 5: far better than its twin
                                with_evidence(pose(300, 100, 5, 0.9f), 60),
                                with_evidence(pose(100, 300, 9, 0.9f), 100),  // 9: no read stands out
                                with_evidence(pose(300, 300, 9, 0.9f), 80),
                                with_evidence(pose(500, 300, 9, 0.9f), 20),
                                with_evidence(pose(500, 500, 12, 0.9f), 30),  // 12: once, kept
                                with_evidence(pose(700, 500, MRT_ID_UNKNOWN, 0.2f), 0),
                                with_evidence(pose(900, 500, 7, 0.9f), 250),  // 7: 2.5 x its twin's, kept
                                with_evidence(pose(900, 700, 7, 0.9f), 100)};
  CHECK(resolve_id_conflicts(v) == 5);
  REQUIRE(v.size() == 9);  // the robots stay, only their IDs go
  CHECK(v[7].id == 7);
  CHECK(v[8].id == MRT_ID_UNKNOWN);
  CHECK(v[8].id_conflict);
  CHECK(v[0].id == 5);
  CHECK(v[1].id == MRT_ID_UNKNOWN);
  for (int k = 2; k < 5; ++k) CHECK(v[k].id == MRT_ID_UNKNOWN);
  CHECK(v[5].id == 12);
  CHECK(v[6].id == MRT_ID_UNKNOWN);
  CHECK(v[1].x == 300);  // positions untouched
}

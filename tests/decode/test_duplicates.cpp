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

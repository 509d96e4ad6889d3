#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "decode/cluster_split.hpp"
#include "test_support.hpp"

using mrt::decode::Candidate;
using mrt::decode::Cluster;
using mrt::decode::cluster_and_split;
using mrt_test::candidate_at;

namespace {

// A robot's cloud of centre candidates: best at its centre, one vote less
// per grid pixel out, none below the detector's threshold of 10.
void add_robot(std::vector<Candidate>& v, int cx, int cy, int peak) {
  for (int dy = -4; dy <= 4; ++dy)
    for (int dx = -4; dx <= 4; ++dx) {
      const int score = peak - std::max(std::abs(dx), std::abs(dy));
      if (score >= 10) v.push_back(candidate_at(cx + dx, cy + dy, score));
    }
}

int clusters_near(const std::vector<Cluster>& cs, double x, double y, double within) {
  return static_cast<int>(std::count_if(cs.begin(), cs.end(), [&](const Cluster& c) {
    return std::hypot(c.x - x, c.y - y) < within;
  }));
}

}  // namespace

TEST_CASE("cluster split: a chain of touching robots comes apart into one cluster each", "[decode][cluster]") {
  // Three robots in a row, R = 13 at full resolution, touching (2 R apart);
  // single linkage at 0.8 R chains them into one cluster.
  std::vector<Candidate> v;
  add_robot(v, 100, 100, 16);
  add_robot(v, 126, 100, 16);
  add_robot(v, 152, 100, 16);
  for (int x = 100; x <= 152; ++x) v.push_back(candidate_at(x, 100, 10));  // the trail between the rings
  const std::vector<Cluster> cs = cluster_and_split(v, 1, 10.4f, 13.0f);
  REQUIRE(cs.size() == 3);
  for (int x : {100, 126, 152}) CHECK(clusters_near(cs, x, 100, 2) == 1);
}

TEST_CASE("cluster split: a weaker robot between two stronger ones is not lost", "[decode][cluster]") {
  // The middle robot's best votes (12) are no better than the trail that
  // chains it to its neighbours: all of them drop out at the level (13) at
  // which the neighbours come apart, and it keeps a cluster of its own.
  for (int scale : {1, 2}) {
    INFO("scale " << scale);
    std::vector<Candidate> v;
    add_robot(v, 100 / scale, 100 / scale, 16);
    add_robot(v, 126 / scale, 100 / scale, 12);
    add_robot(v, 152 / scale, 100 / scale, 15);
    for (int x = 100 / scale; x <= 152 / scale; ++x) v.push_back(candidate_at(x, 100 / scale, 12));
    const std::vector<Cluster> cs = cluster_and_split(v, scale, 10.4f, 13.0f);
    CHECK(clusters_near(cs, 100, 100, 3) == 1);
    CHECK(clusters_near(cs, 126, 100, 4) == 1);
    CHECK(clusters_near(cs, 152, 100, 3) == 1);
    CHECK(cs.size() == 3);
  }
}

TEST_CASE("cluster split: the trail between two touching robots is no robot of its own", "[decode][cluster]") {
  for (int scale : {1, 2}) {
    INFO("scale " << scale);
    std::vector<Candidate> v;
    add_robot(v, 100 / scale, 100 / scale, 16);
    add_robot(v, 126 / scale, 100 / scale, 15);
    for (int x = 100 / scale; x <= 126 / scale; ++x) {
      v.push_back(candidate_at(x, 100 / scale, 10));
      v.push_back(candidate_at(x, 101 / scale, 10));
    }
    const std::vector<Cluster> cs = cluster_and_split(v, scale, 10.4f, 13.0f);
    CHECK(cs.size() == 2);
    CHECK(clusters_near(cs, 100, 100, 3) == 1);
    CHECK(clusters_near(cs, 126, 100, 3) == 1);
  }
}

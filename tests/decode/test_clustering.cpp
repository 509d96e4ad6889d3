#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <random>

#include "decode/clustering.hpp"
#include "test_support.hpp"

using mrt::decode::Candidate;
using mrt::decode::Cluster;
using mrt::decode::cluster_candidates;
using mrt_test::candidate_at;

namespace {

// A blob of candidates like the detector's around one centre.
void add_blob(std::vector<Candidate>& v, int cx, int cy, int half, int color = 0) {
  for (int dy = -half; dy <= half; ++dy)
    for (int dx = -half; dx <= half; ++dx) v.push_back(candidate_at(cx + dx, cy + dy, 20 - std::abs(dx) - std::abs(dy), color));
}

bool same(const std::vector<Cluster>& a, const std::vector<Cluster>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].color != b[i].color || a[i].support != b[i].support ||
        a[i].score_sum != b[i].score_sum)
      return false;
  return true;
}

}  // namespace

TEST_CASE("clustering: empty and degenerate inputs", "[decode][cluster]") {
  CHECK(cluster_candidates(nullptr, 0, 1, 10).empty());
  CHECK(cluster_candidates({}, 1, 10).empty());
  const std::vector<Candidate> two = {candidate_at(5, 5), candidate_at(5, 5)};
  CHECK(cluster_candidates(two, 1, 0.0f).size() == 2);       // nothing links at distance 0
  CHECK(cluster_candidates(two, 1, std::nanf("")).size() == 2);
  CHECK(cluster_candidates(two, 0, 1.0f).size() == 1);       // scale < 1 is taken as 1
  const std::vector<Candidate> edge = {candidate_at(0, 0), candidate_at(65535, 65535), candidate_at(65534, 65535)};
  const auto c = cluster_candidates(edge, 1, 2.0f);
  REQUIRE(c.size() == 2);
  CHECK(c[1].support == 2);
}

TEST_CASE("clustering: Chebyshev distance strictly below d links", "[decode][cluster]") {
  // Full-res distance 10 with d = 10 does not link, 9 does.
  CHECK(cluster_candidates({candidate_at(0, 0), candidate_at(10, 3)}, 1, 10.0f).size() == 2);
  CHECK(cluster_candidates({candidate_at(0, 0), candidate_at(9, 9)}, 1, 10.0f).size() == 1);
  // Scale 2: grid distance 5 is 10 full-res px.
  CHECK(cluster_candidates({candidate_at(0, 0), candidate_at(5, 0)}, 2, 10.0f).size() == 2);
  CHECK(cluster_candidates({candidate_at(0, 0), candidate_at(4, 4)}, 2, 10.0f).size() == 1);
  CHECK(cluster_candidates({candidate_at(0, 0), candidate_at(4, 4)}, 2, 10.5f).size() == 1);
  CHECK(cluster_candidates({candidate_at(0, 0), candidate_at(5, 0)}, 2, 10.5f).size() == 1);
}

TEST_CASE("clustering: weighted mean in full-resolution pixels", "[decode][cluster]") {
  const auto c = cluster_candidates({candidate_at(10, 20, 1), candidate_at(12, 20, 3)}, 2, 10.0f);
  REQUIRE(c.size() == 1);
  CHECK(c[0].x == Approx(2 * 11.5));
  CHECK(c[0].y == Approx(40));
  CHECK(c[0].support == 2);
  CHECK(c[0].score_sum == 4);
  // All scores 0: plain mean.
  const auto z = cluster_candidates({candidate_at(10, 20, 0), candidate_at(12, 20, 0)}, 1, 10.0f);
  REQUIRE(z.size() == 1);
  CHECK(z[0].x == Approx(11));
}

TEST_CASE("clustering: touching markers stay apart, chains merge", "[decode][cluster]") {
  const float d = 0.8f * 13;  // the tracker's default linking distance at R = 13
  std::vector<Candidate> v;
  add_blob(v, 100, 100, 2);
  add_blob(v, 126, 100, 2);  // touching neighbour: centres 2R apart
  auto c = cluster_candidates(v, 1, d);
  REQUIRE(c.size() == 2);
  CHECK(c[0].x == Approx(100));
  CHECK(c[1].x == Approx(126));

  // A chain of candidates 8 px apart links end to end, far beyond d.
  std::vector<Candidate> chain;
  for (int i = 0; i < 20; ++i) chain.push_back(candidate_at(300 + 8 * i, 50 + (i % 2) * 8));
  c = cluster_candidates(chain, 1, d);
  REQUIRE(c.size() == 1);
  CHECK(c[0].support == 20);
}

TEST_CASE("clustering: several clusters merge through one candidate", "[decode][cluster]") {
  std::vector<Candidate> v;
  // Four groups on the diagonals of (500, 500): 18 px apart from each
  // other, so separate, but each 9 px from the hub.
  for (int sx : {-1, 1})
    for (int sy : {-1, 1}) add_blob(v, 500 + 10 * sx, 500 + 10 * sy, 1);
  CHECK(cluster_candidates(v, 1, 10.0f).size() == 4);
  v.push_back(candidate_at(500, 500));  // the hub
  const auto c = cluster_candidates(v, 1, 10.0f);
  REQUIRE(c.size() == 1);
  CHECK(c[0].support == 4 * 9 + 1);
}

TEST_CASE("clustering: colours never link", "[decode][cluster]") {
  std::vector<Candidate> v;
  add_blob(v, 200, 200, 2, 0);
  add_blob(v, 201, 200, 2, 1);
  const auto c = cluster_candidates(v, 1, 10.0f);
  REQUIRE(c.size() == 2);
  CHECK(c[0].color == 0);
  CHECK(c[1].color == 1);
  CHECK(c[1].x == Approx(201));
}

TEST_CASE("clustering: result does not depend on candidate order", "[decode][cluster]") {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> pos(0, 3000), off(-3, 3), col(0, 1);
  std::vector<Candidate> v;
  for (int i = 0; i < 400; ++i) {
    const int cx = pos(rng), cy = pos(rng), color = col(rng);
    for (int k = 0; k < 12; ++k) v.push_back(candidate_at(cx + off(rng), cy + off(rng), 1 + k, color));
  }
  const auto ref = cluster_candidates(v, 1, 10.0f);
  for (int rep = 0; rep < 3; ++rep) {
    std::shuffle(v.begin(), v.end(), rng);
    CHECK(same(cluster_candidates(v, 1, 10.0f), ref));
  }
  for (size_t i = 1; i < ref.size(); ++i) {
    const bool ordered = ref[i - 1].color < ref[i].color ||
                         (ref[i - 1].color == ref[i].color && ref[i - 1].y <= ref[i].y);
    CHECK(ordered);
  }
}

TEST_CASE("clustering: 1M candidates in linear work", "[decode][cluster]") {
  // A dense 1000 x 1000 block (one huge component) plus 100k scattered ones.
  // Not timed (wall clock differs by machine, load and sanitizer build):
  // the work the call counts is bounded by what its design promises,
  // expected O(n). A quadratic pass over the block's million candidates
  // would compare ~5e11 pairs.
  std::vector<Candidate> v;
  v.reserve(1100000);
  for (int y = 0; y < 1000; ++y)
    for (int x = 0; x < 1000; ++x) v.push_back(candidate_at(x, y, (x + y) % 7));
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> pos(2000, 65535);
  for (int i = 0; i < 100000; ++i) v.push_back(candidate_at(pos(rng), pos(rng), 5));
  mrt::decode::ClusterWork work;
  const auto t0 = std::chrono::steady_clock::now();
  const auto c = cluster_candidates(v, 1, 10.0f, &work);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[decode] clustering of %zu candidates: %.1f ms, %zu clusters; %llu hash lookups, %llu probes, "
              "%llu cell pairs, %llu candidate pairs\n",
              v.size(), 1e3 * s, c.size(), (unsigned long long)work.hash_lookups,
              (unsigned long long)work.hash_probes, (unsigned long long)work.cell_pairs,
              (unsigned long long)work.candidate_pairs);
  const uint64_t n = v.size();
  // Cells of side 10 (link distance 10 px at scale 1): one insert per
  // candidate, four neighbour look-ups per cell.
  const uint64_t side = 10;
  CHECK(work.hash_lookups <= 5 * n);
  CHECK(work.hash_lookups >= n);
  // A table at most half full: a few probes per look-up on average, not a
  // scan of clustered slots.
  CHECK(work.hash_probes <= 3 * work.hash_lookups);
  // At most four neighbour cells per cell, and at most side^2 distinct
  // positions in a cell: every candidate meets at most 4 side^2 others.
  CHECK(work.cell_pairs <= 4 * n);
  CHECK(work.candidate_pairs <= 4 * side * side * n);
  // What the early exit on the first linking pair achieves on this input:
  // 10.9M comparisons (about 10 per candidate, 1055 per cell pair of
  // 100 x 100 possible); twice that is a regression, not noise (the count
  // does not depend on the machine).
  CHECK(work.candidate_pairs <= 20 * n);
  REQUIRE(c.size() > 1000);
  const auto big = std::max_element(c.begin(), c.end(), [](const Cluster& a, const Cluster& b) {
    return a.support < b.support;
  });
  CHECK(big->support == 1000000);
}

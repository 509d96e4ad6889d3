// A small seeded generator with our own distributions, so that a seed gives
// the same frame on every standard library (std::normal_distribution is
// implementation-defined).
#pragma once

#include <cmath>
#include <cstdint>

namespace mrt::render {

class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull) {}

  // splitmix64: tiny state, passes BigCrush, good enough for test scenes.
  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int below(int n) { return static_cast<int>(uniform() * n); }  // 0..n-1
  // Box-Muller; the spare value is kept so each call costs half a transform.
  double gaussian() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u = 1.0 - uniform();  // (0, 1]: log() stays finite
    double v = uniform();
    double r = std::sqrt(-2.0 * std::log(u));
    spare_ = r * std::sin(2.0 * M_PI * v);
    has_spare_ = true;
    return r * std::cos(2.0 * M_PI * v);
  }

  // The generator for one purpose (`tag`) of a seed. Generators of nearby
  // seeds walk one sequence a few steps apart (Rng(s + 1) is Rng(s) shifted
  // by a draw), so the seed is hashed first: seeds s and s + 1 then give
  // unrelated streams.
  static Rng stream(uint64_t seed, uint64_t tag) { return Rng(Rng(seed ^ tag).next()); }

 private:
  uint64_t state_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace mrt::render

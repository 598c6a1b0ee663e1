// Rng: the project's seeded random source (xoshiro256** seeded through splitmix64). Unlike the
// standard distributions, its draws are specified here, so the same seed gives the same numbers
// on every compiler and platform. Not thread-safe: give each thread its own Rng. StableHash: a
// string's hash for deriving seeds, the same everywhere (unlike std::hash).
#pragma once

#include <cstdint>
#include <string_view>

namespace gf::core {

class Rng {
 public:
  explicit Rng(uint64_t seed);

  uint64_t NextU64();
  // Uniform in [0, 1), 53 random bits.
  double Uniform01();
  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }
  // Uniform integer in [0, n); n must be positive.
  uint64_t Below(uint64_t n);
  // Standard normal (Box-Muller, one draw per call).
  double Normal();

 private:
  uint64_t s_[4];
};

// 64-bit FNV-1a of the bytes of `text`: specified, so the same on every compiler, standard
// library and platform (std::hash is not). Not for security.
uint64_t StableHash(std::string_view text);

}  // namespace gf::core

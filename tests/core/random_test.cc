#include <set>

#include <gtest/gtest.h>

#include <core/random.h>

namespace gf::core {
namespace {

TEST(RngTest, SameSeedSameSequenceDifferentSeedDifferent) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.NextU64();
    EXPECT_EQ(x, b.NextU64());
    EXPECT_NE(x, c.NextU64());
  }
}

TEST(RngTest, KnownFirstDrawPinsTheAlgorithm) {
  // xoshiro256** seeded by splitmix64(0): a change here changes every generated scene.
  Rng rng(0);
  EXPECT_EQ(rng.NextU64(), 0x99ec5f36cb75f2b4ULL);
}

TEST(RngTest, UniformStaysInRangeAndBelowIsUnbiasedEnough) {
  Rng rng(7);
  int counts[5] = {};
  for (int i = 0; i < 50000; ++i) {
    const double u = rng.Uniform(-2.0, 3.0);
    ASSERT_GE(u, -2.0);
    ASSERT_LT(u, 3.0);
    ++counts[rng.Below(5)];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
}

TEST(StableHashTest, IsFnv1a64) {
  // The published FNV-1a 64-bit test vectors: a change here changes every seed derived from a
  // name (the synthetic operators' per-robot seeds).
  EXPECT_EQ(StableHash(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(StableHash("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(StableHash("foobar"), 0x85944171f73967e8ULL);
  EXPECT_NE(StableHash("r1"), StableHash("r2"));
}

}  // namespace
}  // namespace gf::core

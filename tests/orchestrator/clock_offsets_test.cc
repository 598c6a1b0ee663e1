#include <gtest/gtest.h>

#include <orchestrator/clock_offsets.h>

namespace gf::orchestrator {
namespace {

constexpr int64_t kS = 1'000'000'000;
constexpr int64_t kNow = 1'800'000'000 * kS;

TEST(ClockOffsetsTest, TheMeasureIsTheLargestDifferenceOnceThreeSamplesCame) {
  ClockOffsets clocks;
  // A worker an hour ahead whose first sample, kept in its writer's history, is 6 s old.
  EXPECT_FALSE(clocks.Observe("r1", kNow + 3600 * kS - 6 * kS, kNow).has_value());
  EXPECT_FALSE(clocks.Observe("r1", kNow + 3600 * kS - kS / 50, kNow + kS).has_value());
  EXPECT_FALSE(clocks.Of("r1").has_value());
  const auto first = clocks.Observe("r1", kNow + 2 * kS + 3600 * kS - kS / 100, kNow + 2 * kS);
  ASSERT_TRUE(first.has_value());
  EXPECT_NEAR(*first, 3600.0 - 0.01, 1e-6);
  EXPECT_TRUE(clocks.ShouldWarn("r1"));
  EXPECT_FALSE(clocks.ShouldWarn("r1"));  // once per process
  // A slower sample changes nothing; a better one by more than the step is reported.
  EXPECT_FALSE(clocks.Observe("r1", kNow + 3600 * kS - kS, kNow + 3 * kS - kS).has_value());
  EXPECT_FALSE(clocks.Observe("r1", kNow + 3600 * kS - kS / 200, kNow).has_value());
  // A new process of the robot starts over.
  clocks.Forget("r1");
  EXPECT_FALSE(clocks.Of("r1").has_value());
}

TEST(ClockOffsetsTest, AClockWithinASecondIsMeasuredButNotWarnedAbout) {
  ClockOffsets clocks;
  for (int i = 0; i < 3; ++i) (void)clocks.Observe("r2", kNow + i * kS - kS / 20, kNow + i * kS);
  ASSERT_TRUE(clocks.Of("r2").has_value());
  EXPECT_NEAR(*clocks.Of("r2"), -0.05, 1e-6);
  EXPECT_FALSE(clocks.ShouldWarn("r2"));
}

}  // namespace
}  // namespace gf::orchestrator

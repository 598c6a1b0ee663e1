// The clocks of a scale model: a ScaledClock over a manual clock (deterministic), and the
// process's wall clock slowed down, with the real waits that stand for its seconds lengthened.
#include <chrono>

#include <gtest/gtest.h>

#include <core/clock.h>

#include "../support/manual_clock.h"

namespace gf::core {
namespace {

TEST(ClockTest, AScaledClockRunsSlowerFromItsEpoch) {
  gf::testing::ManualClock base;
  const int64_t epoch = base.NowNs();
  base.Advance(10.0);  // before it was made: its epoch need not be now
  const ScaledClock model(base, epoch, 4.0);
  EXPECT_EQ(model.NowNs() - epoch, 2'500'000'000);
  base.Advance(2.0);
  EXPECT_EQ(model.NowNs() - epoch, 3'000'000'000);
}

TEST(ClockTest, ASlowedWallClockLengthensItsSleepsAndRealWaits) {
  SetWallTimeScale(4.0);
  EXPECT_EQ(WallTimeScale(), 4.0);
  EXPECT_DOUBLE_EQ(RealDuration(1.5).count(), 6.0);
  const auto real0 = std::chrono::steady_clock::now();
  const double wall0 = WallSeconds();
  SleepUntil(wall0 + 0.05);
  const double real =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - real0).count();
  const double wall = WallSeconds() - wall0;
  EXPECT_GE(real, 0.2 - 1e-3) << "a sleep of 0.05 model seconds is 0.2 s of real time";
  EXPECT_NEAR(wall, real / 4.0, 2e-3);
  SetWallTimeScale(0.5);  // never faster than real time
  EXPECT_EQ(WallTimeScale(), 1.0);
  EXPECT_DOUBLE_EQ(RealDuration(1.5).count(), 1.5);
}

}  // namespace
}  // namespace gf::core

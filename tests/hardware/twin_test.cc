#include <cmath>

#include <gtest/gtest.h>
#include <tests/hardware/twin_harness.h>

#include <core/clock.h>
#include <idl/dds_bus.h>

namespace gf::hardware {
namespace {

using testing::SleepS;
using testing::TwinHarness;

TEST(TwinTest, ItObeysCmdVelAndItsWatchdogStopsItWhenCommandsStop) {
  TwinHarness h;
  const double x0 = h.Last().x;
  h.Drive({{0.05, 0.0, 0.0}, {}}, 1.0);  // 5 cm at 5 cm/s
  SleepS(0.6);                           // past the 200 ms watchdog
  const testing::EeSample stopped = h.Last();
  // 1 s of commands plus at most the watchdog's 0.2 s: 5 to 6 cm (and a little timing slack).
  EXPECT_GT(stopped.x - x0, 0.045);
  EXPECT_LT(stopped.x - x0, 0.062);
  SleepS(0.3);
  EXPECT_DOUBLE_EQ(h.Last().x, stopped.x) << "the robot moves without commands";
  EXPECT_GE(h.twin_->stats().watchdog_stops, 1u);
  EXPECT_GE(h.twin_->stats().commands, 40u);
}

TEST(TwinTest, ItClampsCommandsToItsVelocityLimit) {
  TwinOptions o;
  o.max_linear_m_s = 0.02;
  TwinHarness h(o);
  const double x0 = h.Last().x;
  h.Drive({{0.5, 0.0, 0.0}, {}}, 1.0);
  SleepS(0.4);
  const double moved = h.Last().x - x0;
  EXPECT_GT(moved, 0.015);
  EXPECT_LT(moved, 0.026);  // 2 cm/s for 1 s and the watchdog's 0.2 s at most
}

// The emergency stop is checked at every physics tick of the twin (1/120 s): within 100 ms of
// the stop being published, motion capture shows the robot standing still although commands keep
// coming; it moves again only after the stop is released.
TEST(TwinTest, TheEmergencyStopHaltsItWithin100msUntilReleased) {
  TwinHarness h;
  std::atomic<bool> driving{true};
  std::thread driver([&] {
    while (driving) h.Drive({{0.03, 0.0, 0.0}, {}}, 0.1);
  });
  SleepS(0.5);
  const double before = h.Last().x;
  const int64_t pressed_ns = core::UnixTimeNs();
  ASSERT_TRUE(h.estop_->Publish({true}).ok());
  SleepS(0.6);
  const std::vector<testing::EeSample> samples = h.Samples();
  std::optional<double> halted_x;
  int after = 0;
  for (const testing::EeSample& s : samples) {
    if (s.stamp_ns < pressed_ns + 100'000'000) continue;
    if (!halted_x) halted_x = s.x;
    EXPECT_DOUBLE_EQ(s.x, *halted_x)
        << "moved " << static_cast<double>(s.stamp_ns - pressed_ns) / 1e6
        << " ms after the emergency stop";
    ++after;
  }
  EXPECT_GT(after, 30);  // 0.5 s at 120 Hz
  EXPECT_TRUE(h.twin_->halted());
  EXPECT_EQ(h.twin_->stats().estops, 1u);
  ASSERT_TRUE(halted_x.has_value());
  EXPECT_GT(*halted_x, before - 1e-9);
  // Released: it obeys again.
  ASSERT_TRUE(h.estop_->Publish({false}).ok());
  SleepS(0.5);
  driving = false;
  driver.join();
  EXPECT_FALSE(h.twin_->halted());
  EXPECT_GT(h.Last().x, *halted_x + 0.005);
}

TEST(TwinTest, ASetupRequestResetsItToTheSceneAndItsObjectsAppearOnMotionCapture) {
  TwinHarness h;
  const core::Scene next = testing::QuickScene(2);
  std::mutex mutex;
  std::map<std::string, idl::ros2::PoseStamped> seen;
  for (const core::SceneObject& o : next.objects) {
    ASSERT_TRUE(h.node_
                    ->Subscribe<idl::ros2::PoseStamped>(
                        RobotTopics{"t1"}.mocap(o.name), idl::ros2::Qos::kSensorData,
                        [&, name = o.name](const idl::ros2::PoseStamped& m) {
                          const std::lock_guard<std::mutex> lock(mutex);
                          seen[name] = m;
                        })
                    .ok());
  }
  h.Drive({{0.05, 0.0, 0.0}, {}}, 0.4);  // move away from the start first
  const std::string request =
      R"({"request": "test/1", "scene": )" + sim::WriteSceneJson(next) + "}";
  ASSERT_TRUE(h.setup_->Publish({request}).ok());
  ASSERT_TRUE(h.setup_->Publish({request}).ok());  // repeated: applied once
  ASSERT_TRUE(h.setup_->Publish({"not a set-up request"}).ok());
  for (int k = 0; k < 300 && h.twin_->stats().resets == 0; ++k) SleepS(0.01);
  SleepS(0.1);
  ASSERT_EQ(h.twin_->stats().resets, 1u);
  SleepS(0.3);
  const std::lock_guard<std::mutex> lock(mutex);
  for (const core::SceneObject& o : next.objects) {
    ASSERT_EQ(seen.count(o.name), 1u) << o.name;
    EXPECT_NEAR(seen[o.name].position.x, o.pose.x, 1e-3) << o.name;
    EXPECT_NEAR(seen[o.name].position.y, o.pose.y, 1e-3) << o.name;
    EXPECT_EQ(seen[o.name].frame_id, "world");
  }
  EXPECT_NEAR(h.Last().x, next.robot.x, 1e-3);  // the robot is back at the start
}

TEST(TwinTest, PerturbedPhysicsIsDrawnFromTheRangesWithTheSeed) {
  TwinOptions o;
  o.friction_scale = {0.5, 1.5};
  o.mass_scale = {2.0, 2.0};
  o.seed = 7;
  TwinHarness a(o);
  const std::string drawn = a.twin_->Describe();
  EXPECT_NE(drawn.find("mass x2.00"), std::string::npos) << drawn;
  EXPECT_EQ(drawn.find("friction x1.00"), std::string::npos) << drawn;
  a.Stop();
  TwinHarness b(o);
  EXPECT_EQ(b.twin_->Describe(), drawn);  // the same seed, the same draws
}

TEST(ScaleRangeTest, RangesParseOrSayWhatIsWrong) {
  auto r = ParseScaleRange("0.5:1.5");
  ASSERT_TRUE(r.ok());
  EXPECT_DOUBLE_EQ(r->min, 0.5);
  EXPECT_DOUBLE_EQ(r->max, 1.5);
  r = ParseScaleRange("2");
  ASSERT_TRUE(r.ok());
  EXPECT_DOUBLE_EQ(r->max, 2.0);
  EXPECT_NE(ParseScaleRange("1.5:0.5").message().find("0 < A <= B"), std::string::npos);
  EXPECT_NE(ParseScaleRange("0:1").message().find("0 < A <= B"), std::string::npos);
  EXPECT_NE(ParseScaleRange("a:b").message().find("write A:B"), std::string::npos);
  EXPECT_NE(ParseScaleRange("1:2x").message().find("write A:B"), std::string::npos);
}

}  // namespace
}  // namespace gf::hardware

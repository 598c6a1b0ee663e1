// The ros2 backend (Ros2Link, Ros2Robot) driving an in-process hardware twin over Cyclone DDS.
#include <atomic>
#include <future>

#include <gtest/gtest.h>
#include <tests/hardware/twin_harness.h>

#include <hardware/ros2_link.h>
#include <hardware/topics.h>
#include <sim/physics_settings.h>

namespace gf::hardware {
namespace {

using testing::SleepS;
using testing::TwinHarness;
using worker::grtc::ExecutionFailure;

struct Backend {
  explicit Backend(TwinHarness& twin, const core::Scene& scene) {
    Ros2Options o;
    o.ns = "t1";
    o.dds = twin.options_.dds;
    auto made = Ros2Link::Create(o);
    EXPECT_TRUE(made.ok()) << made.message();
    link = std::move(made).value();
    auto m = sim::WorldModel::Create(scene, sim::PhysicsSettings::Fast());
    EXPECT_TRUE(m.ok()) << m.message();
    model = std::move(m).value();
    auto r = link->ForJob(*model, cancel);
    EXPECT_TRUE(r.ok()) << r.message();
    robot = std::move(r).value();
  }
  std::atomic<bool> cancel{false};
  std::unique_ptr<Ros2Link> link;
  std::unique_ptr<sim::WorldModel> model;
  std::unique_ptr<worker::grtc::RobotBackend> robot;
};

TEST(Ros2RobotTest, ItSetsUpReadsTheStateAndExecutesAPlanOnTheTwin) {
  TwinHarness twin({}, 2);  // the twin starts on another scene: the job asks for its own
  const core::Scene scene = testing::QuickScene(1);
  Backend b(twin, scene);
  EXPECT_EQ(b.robot->Name(), "ros2");
  ASSERT_TRUE(b.robot->Activate().ok());
  EXPECT_EQ(twin.twin_->stats().resets, 1u);
  auto state = b.robot->ReadState();
  ASSERT_TRUE(state.ok()) << state.message();
  EXPECT_NEAR(b.robot->world().RobotPose().x, scene.robot.x, 1e-3);
  for (size_t i = 0; i < scene.objects.size(); ++i)
    EXPECT_NEAR(b.robot->world().ObjectPose(i).x, scene.objects[i].pose.x, 1e-3);

  int samples = 0;
  const worker::grtc::Execution e =
      b.robot->Execute({{{0.05, 0.0, 0.0}, 1.0}}, [&](const sim::World&) { ++samples; });
  EXPECT_TRUE(e.ok()) << e.detail;
  EXPECT_GE(samples, 8);  // about every 0.1 s
  EXPECT_NEAR(b.robot->world().RobotPose().x, scene.robot.x + 0.05, 0.008);
  EXPECT_TRUE(b.link->Health().fault.empty());
}

TEST(Ros2RobotTest, StaleMotionCapturePausesTheRobotWithAFaultUntilItReturns) {
  TwinHarness twin;
  Backend b(twin, testing::QuickScene(1));
  ASSERT_TRUE(b.robot->Activate().ok());
  twin.Stop();  // motion capture goes quiet
  SleepS(0.7);  // past the 0.5 s limit
  auto read = std::async(std::launch::async, [&] { return b.robot->ReadState(); });
  SleepS(0.5);
  EXPECT_EQ(read.wait_for(std::chrono::seconds(0)), std::future_status::timeout)
      << "the state was read from stale motion capture";
  const worker::node::RobotHealth paused = b.link->Health();
  EXPECT_FALSE(paused.halted);
  EXPECT_NE(paused.fault.find("motion capture stale: end_effector, o1"), std::string::npos)
      << paused.fault;
  twin.Start();
  ASSERT_EQ(read.wait_for(std::chrono::seconds(5)), std::future_status::ready);
  EXPECT_TRUE(read.get().ok());
  EXPECT_TRUE(b.link->Health().fault.empty());

  // While executing, it stops at once.
  auto exec = std::async(std::launch::async, [&] {
    return b.robot->Execute({{{0.03, 0.0, 0.0}, 3.0}}, {});
  });
  SleepS(0.5);
  twin.Stop();
  ASSERT_EQ(exec.wait_for(std::chrono::seconds(2)), std::future_status::ready);
  const worker::grtc::Execution e = exec.get();
  EXPECT_EQ(e.failure, ExecutionFailure::kMotionCaptureLost);
  EXPECT_NE(e.detail.find("motion capture stale"), std::string::npos) << e.detail;
}

TEST(Ros2RobotTest, TheEmergencyStopEndsAnExecutionAndHaltsUntilReleased) {
  TwinHarness twin;
  Backend b(twin, testing::QuickScene(1));
  ASSERT_TRUE(b.robot->Activate().ok());
  auto exec = std::async(std::launch::async, [&] {
    return b.robot->Execute({{{0.03, 0.0, 0.0}, 5.0}}, {});
  });
  SleepS(0.5);
  ASSERT_TRUE(twin.estop_->Publish({true}).ok());
  ASSERT_EQ(exec.wait_for(std::chrono::seconds(1)), std::future_status::ready);
  const worker::grtc::Execution e = exec.get();
  EXPECT_EQ(e.failure, ExecutionFailure::kEmergencyStop);
  EXPECT_EQ(e.detail, "emergency stop on /t1/estop");
  EXPECT_TRUE(b.link->Health().halted);
  EXPECT_EQ(b.link->Health().fault, "emergency stop on /t1/estop");
  auto state = b.robot->ReadState();
  EXPECT_FALSE(state.ok());
  EXPECT_EQ(state.message(), "emergency stop on /t1/estop");
  ASSERT_TRUE(twin.estop_->Publish({false}).ok());
  for (int k = 0; k < 100 && b.link->Health().halted; ++k) SleepS(0.01);
  EXPECT_FALSE(b.link->Health().halted);
  EXPECT_TRUE(b.robot->ReadState().ok());
}

TEST(Ros2RobotTest, ARobotThatCannotFollowThePlanIsStoppedForDeviating) {
  TwinOptions slow;
  slow.max_linear_m_s = 0.02;  // weaker actuators than the plan assumes
  TwinHarness twin(slow);
  Backend b(twin, testing::QuickScene(1));
  ASSERT_TRUE(b.robot->Activate().ok());
  const worker::grtc::Execution e = b.robot->Execute({{{0.1, 0.0, 0.0}, 3.0}}, {});
  EXPECT_EQ(e.failure, ExecutionFailure::kDeviation);
  EXPECT_NE(e.detail.find("from the plan's path"), std::string::npos) << e.detail;
  // 5 cm off after about 0.6 s (0.1 m/s asked, 0.02 m/s done): stopped long before the end.
  ASSERT_FALSE(e.robot_path.empty());
  EXPECT_LT(e.robot_path.back().x() - twin.options_.scene.robot.x, 0.03);
}

// A latched (transient-local) stop pressed before the robot's link exists reaches it when it
// joins: the worker starts halted. A plain release from any writer frees it.
TEST(Ros2RobotTest, ALinkMadeWhileALatchedEmergencyStopIsPressedStartsHalted) {
  TwinHarness twin;
  auto latched =
      twin.node_->Advertise<idl::ros2::Bool>(RobotTopics{"t1"}.estop(), idl::ros2::Qos::kLatched);
  ASSERT_TRUE(latched.ok()) << latched.message();
  ASSERT_TRUE((*latched)->Publish({true}).ok());
  for (int k = 0; k < 250 && !twin.twin_->halted(); ++k) SleepS(0.02);
  EXPECT_TRUE(twin.twin_->halted());
  Ros2Options o;
  o.ns = "t1";
  o.dds = twin.options_.dds;
  auto link = Ros2Link::Create(o);
  ASSERT_TRUE(link.ok()) << link.message();
  for (int k = 0; k < 250 && !(*link)->halted(); ++k) SleepS(0.02);
  EXPECT_TRUE((*link)->halted()) << "a link made while the stop was pressed never heard it";
  EXPECT_TRUE((*link)->Health().halted);
  ASSERT_TRUE(twin.estop_->Publish({false}).ok());
  for (int k = 0; k < 250 && (*link)->halted(); ++k) SleepS(0.02);
  EXPECT_FALSE((*link)->halted());
  EXPECT_FALSE(twin.twin_->halted());
}

TEST(Ros2RobotTest, ActivationGivesUpWhenCancelled) {
  TwinHarness twin({}, 2);
  Backend b(twin, testing::QuickScene(1));
  twin.Stop();  // nobody will set the shelf up
  b.cancel = true;
  const core::Status s = b.robot->Activate();
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "cancelled");
}

TEST(Ros2RobotTest, BadOptionsAreRefusedWithTheReason) {
  Ros2Options o;
  EXPECT_EQ(CheckOptions(o), "a ros2 robot needs a namespace (--namespace)");
  o.ns = "/r1";
  EXPECT_NE(CheckOptions(o).find("without leading or trailing '/'"), std::string::npos);
  o.ns = "r 1";
  EXPECT_NE(CheckOptions(o).find("ROS 2 names are letters"), std::string::npos);
  o.ns = "lab/r1";
  EXPECT_EQ(CheckOptions(o), "");
  o.command_rate_hz = 1.0;
  EXPECT_EQ(CheckOptions(o), "the command rate must be within [5, 1000] Hz");
}

}  // namespace
}  // namespace gf::hardware

// A worker whose robot is halted by its emergency stop, and the orchestrator's Fleet, in one
// process over real Cyclone DDS on loopback. A job given to it before the orchestrator has heard
// of the stop is taken back at the worker's next halted report, and the worker drops it: released,
// the robot runs nothing on its own, and takes the same job when it is given again. The robot is
// our own seam (a provider whose health the test sets, and which refuses every job, so that a job
// it is given ends at once with that refusal as its result).
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <idl/dds_bus.h>
#include <orchestrator/fleet.h>
#include <sim/scene_json.h>
#include <worker/node/worker_node.h>

#include "../worker/worker_scenes.h"
#include "fleet_with_worker.h"

namespace gf {
namespace {

using ::testing::HasSubstr;

class SwitchedRobot : public worker::node::RobotProvider {
 public:
  std::string_view Backend() const override { return "ros2"; }
  core::Result<std::unique_ptr<worker::grtc::RobotBackend>> ForJob(
      const sim::WorldModel&, const std::atomic<bool>&) override {
    ++jobs_;
    return core::Status::Error("this test's robot runs no job");
  }
  worker::node::RobotHealth Health() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    return health_;
  }
  void Set(worker::node::RobotHealth health) {
    std::lock_guard<std::mutex> lock(mutex_);
    health_ = std::move(health);
  }
  int jobs() const { return jobs_; }

 private:
  mutable std::mutex mutex_;
  worker::node::RobotHealth health_;
  std::atomic<int> jobs_{0};
};

class HaltedWorkerTest : public ::testing::Test, protected gf::testing::FleetWithWorker {
 protected:
  void SetUp() override {
    robot_.Set({true, "emergency stop on /h1/estop"});
    ASSERT_TRUE(StartFleetAndWorker(&robot_));
  }

  void TearDown() override { StopFleetAndWorker(); }

  // r1 as the fleet last heard it, once `ok` holds or `timeout_s` has passed.
  orchestrator::WorkerInfo WorkerUntil(
      const std::function<bool(const orchestrator::WorkerInfo&)>& ok, double timeout_s) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    orchestrator::WorkerInfo w;
    do {
      const auto all = fleet_->Workers();
      if (!all.empty()) w = all[0];
      if (ok(w)) return w;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    } while (std::chrono::steady_clock::now() < deadline);
    return w;
  }

  static orchestrator::JobOrder Order() {
    const core::Scene scene = worker::testing::Cylinders({{1.70, 0.0}});
    orchestrator::JobSettings settings;
    settings.guidance = core::JobGuidance::kNone;
    settings.time_limit_s = 10.0;
    settings.push_time_limit_s = 2.0;
    return {"job-1", scene, sim::WriteSceneJson(scene), settings, 1, 100};
  }

  SwitchedRobot robot_;
};

TEST_F(HaltedWorkerTest, AJobGivenBeforeTheStopWasHeardIsTakenBackAndRunsWhenGivenAgain) {
  using orchestrator::WorkerInfo;
  const WorkerInfo halted =
      WorkerUntil([](const WorkerInfo& w) { return w.state == core::RobotState::kHalted; }, 10.0);
  ASSERT_EQ(halted.state, core::RobotState::kHalted);
  EXPECT_TRUE(fleet_->IdleWorkers().empty());
  // As an orchestrator that had missed the stop would: the job goes to the halted robot.
  const orchestrator::JobOrder order = Order();
  ASSERT_TRUE(fleet_->Assign(order, "r1").ok());
  // The worker says it is halted again within 2 s; that report names no job, so the job comes
  // back.
  std::optional<orchestrator::FleetEvent> event = fleet_->NextEvent(10.0);
  ASSERT_TRUE(event.has_value()) << "the job was never taken back";
  const auto* returned = std::get_if<orchestrator::JobReturned>(&*event);
  ASSERT_NE(returned, nullptr);
  EXPECT_EQ(returned->job_id, "job-1");
  EXPECT_THAT(returned->reason, HasSubstr("emergency stop on /h1/estop"));
  EXPECT_EQ(fleet_->Workers()[0].job_id, "");
  // Released, the robot is idle and runs nothing: the worker dropped the job.
  robot_.Set({});
  const WorkerInfo released =
      WorkerUntil([](const WorkerInfo& w) { return w.state == core::RobotState::kIdle; }, 10.0);
  EXPECT_EQ(released.state, core::RobotState::kIdle);
  EXPECT_FALSE(fleet_->NextEvent(3.0).has_value()) << "something ran after the release";
  EXPECT_EQ(robot_.jobs(), 0);
  // Given again (the same job id, a new assignment), it is taken and runs.
  ASSERT_TRUE(fleet_->Assign(order, "r1").ok());
  event = fleet_->NextEvent(30.0);
  ASSERT_TRUE(event.has_value()) << "the job given again never ended";
  const auto* finished = std::get_if<orchestrator::JobFinished>(&*event);
  ASSERT_NE(finished, nullptr);
  EXPECT_EQ(finished->job_id, "job-1");
  EXPECT_THAT(finished->result_json, HasSubstr("this test's robot runs no job"));
  EXPECT_EQ(robot_.jobs(), 1);
}

}  // namespace
}  // namespace gf

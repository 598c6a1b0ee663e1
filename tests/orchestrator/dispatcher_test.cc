// The Dispatcher between the fleet (on the fake bus, a manual clock) and a real SQLite ledger:
// what becomes of a job is what the ledger says, also when its worker sends a result that cannot
// be recorded.
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <analytics/database.h>
#include <orchestrator/dispatcher.h>
#include <orchestrator/fleet.h>
#include <orchestrator/ledger.h>

#include "../support/fake_bus.h"
#include "../support/manual_clock.h"
#include "../support/recording_fleet_log.h"
#include "../support/scratch_dir.h"
#include "job_status.h"

namespace gf::orchestrator {
namespace {

using ::testing::HasSubstr;

class DispatcherTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto fleet = Fleet::Create(wire_.Join("orchestrator"), log_, clock_);
    ASSERT_TRUE(fleet.ok()) << fleet.message();
    fleet_ = std::move(*fleet);
    auto ledger = Ledger::Open(dir_ / "fleet.db", clock_);
    ASSERT_TRUE(ledger.ok()) << ledger.message();
    ledger_ = std::move(ledger).value();
    jobs_ = ExpandJobs(experiment_);
    auto id = ledger_->Begin(experiment_, jobs_, false);
    ASSERT_TRUE(id.ok()) << id.message();
    experiment_id_ = *id;
    robot_ = wire_.Join("r1");
    ASSERT_TRUE(robot_->Start().ok());
    robot_->Subscribe([this](const idl::JobAssignment& a) { assigned_.push_back(a.job_id); });
    idl::WorkerAnnouncement hello;
    hello.backend = "sim";
    ASSERT_TRUE(robot_->Publish(hello).ok());
  }
  std::string Status(const std::string& job_id) {
    return gf::testing::JobStatus(*ledger_, experiment_id_, job_id);
  }
  Dispatch First() {
    Dispatch d;
    d.job = jobs_[0];
    d.order.job_id = jobs_[0].id;
    d.order.settings.time_limit_s = 300.0;
    d.order.settings.push_time_limit_s = 10.0;
    return d;
  }

  gf::testing::ScratchDir dir_{"gf_dispatcher"};
  gf::testing::ManualClock clock_;
  gf::testing::FakeWire wire_{clock_};
  gf::testing::RecordingFleetLog log_;
  std::unique_ptr<Fleet> fleet_;
  const Experiment experiment_ = DefaultExperiment();
  std::vector<JobSpec> jobs_;
  std::unique_ptr<Ledger> ledger_;
  int64_t experiment_id_ = 0;
  std::unique_ptr<gf::testing::FakeBus> robot_;
  std::vector<std::string> assigned_;
};

// A result that is not what a worker writes (anyone on the wire can send one for the job its
// robot runs) interrupts the job with the reason, never throws, and --resume runs it again.
TEST_F(DispatcherTest, AMalformedResultInterruptsTheJobWithTheReasonAndResumeRunsItAgain) {
  std::vector<std::string> progress;
  Dispatcher dispatcher(*fleet_, *ledger_, true,
                        [&](const std::string& l) { progress.push_back(l); });
  dispatcher.Add(First());
  dispatcher.Step(0.0);  // assigns it
  ASSERT_EQ(assigned_, std::vector<std::string>{jobs_[0].id});
  EXPECT_EQ(Status(jobs_[0].id), "running");
  idl::JobResult result;
  result.job_id = jobs_[0].id;
  result.result_json = R"({"success": true, "actions_proposed": 1e300})";
  ASSERT_TRUE(robot_->Publish(result).ok());
  dispatcher.Step(0.0);  // the result arrives
  EXPECT_EQ(dispatcher.done(), 0);
  EXPECT_EQ(dispatcher.interrupted(), 1);
  EXPECT_TRUE(dispatcher.idle());
  EXPECT_EQ(Status(jobs_[0].id), "interrupted");
  auto db = analytics::Database::Open(dir_ / "fleet.db");
  ASSERT_TRUE(db.ok()) << db.message();
  auto why = (*db)->Query("SELECT reason FROM job_interruptions WHERE job_id = ?", {jobs_[0].id});
  ASSERT_TRUE(why.ok()) << why.message();
  ASSERT_EQ(why->size(), 1u);
  EXPECT_THAT(analytics::AsText((*why)[0][0]), HasSubstr("actions_proposed"));

  // `guidefleet run --resume` (a new orchestrator, the same database): the job is to run again.
  ledger_.reset();
  auto reopened = Ledger::Open(dir_ / "fleet.db", clock_);
  ASSERT_TRUE(reopened.ok()) << reopened.message();
  std::vector<JobSpec> again = ExpandJobs(experiment_);
  auto resumed = (*reopened)->Begin(experiment_, again, true);
  ASSERT_TRUE(resumed.ok()) << resumed.message();
  EXPECT_EQ(*resumed, experiment_id_);
  EXPECT_EQ(again[0].status, "pending");
  EXPECT_EQ(again[0].attempts, 1);
}

// A job given to a robot whose emergency stop the orchestrator had not yet heard of: the robot's
// halted report, naming no job, gives it back; the ledger says why, the worker is told to drop
// it, and it is the first to run again once the robot is released (even without rerun on loss).
TEST_F(DispatcherTest, AJobAHaltedRobotNeverStartedRunsAgainOnceItIsReleased) {
  std::vector<std::string> progress, dropped;
  robot_->Subscribe([&](const idl::JobCancel& c) { dropped.push_back(c.job_id); });
  Dispatcher dispatcher(*fleet_, *ledger_, /*rerun_on_loss=*/false,
                        [&](const std::string& l) { progress.push_back(l); });
  dispatcher.Add(First());
  dispatcher.Step(0.0);  // assigns it: the orchestrator has not heard of the stop yet
  ASSERT_EQ(assigned_, std::vector<std::string>{jobs_[0].id});
  idl::RobotStatus halted;
  halted.state = core::RobotState::kHalted;
  halted.fault = "emergency stop on /h1/estop";
  ASSERT_TRUE(robot_->Publish(halted).ok());
  dispatcher.Step(0.0);  // the job comes back
  EXPECT_EQ(dropped, std::vector<std::string>{jobs_[0].id});
  EXPECT_EQ(dispatcher.pending(), 1u);
  EXPECT_EQ(dispatcher.interrupted(), 0);
  EXPECT_EQ(Status(jobs_[0].id), "pending");
  auto db = analytics::Database::Open(dir_ / "fleet.db");
  ASSERT_TRUE(db.ok()) << db.message();
  auto why = (*db)->Query("SELECT reason FROM job_interruptions WHERE job_id = ?", {jobs_[0].id});
  ASSERT_TRUE(why.ok()) << why.message();
  ASSERT_EQ(why->size(), 1u);
  EXPECT_THAT(analytics::AsText((*why)[0][0]), HasSubstr("halted"));
  dispatcher.Step(0.0);  // still halted: not given again
  EXPECT_EQ(assigned_.size(), 1u);
  ASSERT_TRUE(robot_->Publish(halted).ok());  // its repeat takes back nothing more
  EXPECT_EQ(dropped.size(), 1u);
  idl::RobotStatus released;
  released.state = core::RobotState::kIdle;
  ASSERT_TRUE(robot_->Publish(released).ok());
  dispatcher.Step(0.0);
  EXPECT_EQ(assigned_, (std::vector<std::string>{jobs_[0].id, jobs_[0].id}));
  EXPECT_EQ(Status(jobs_[0].id), "running");
}

// A halted report that names the job is of a job that started (the stop cancels it, and its
// result says so): it is not taken back.
TEST_F(DispatcherTest, AJobHaltedWhileRunningIsNotTakenBack) {
  std::vector<std::string> dropped;
  robot_->Subscribe([&](const idl::JobCancel& c) { dropped.push_back(c.job_id); });
  Dispatcher dispatcher(*fleet_, *ledger_, false, [](const std::string&) {});
  dispatcher.Add(First());
  dispatcher.Step(0.0);
  idl::RobotStatus planning;
  planning.job_id = jobs_[0].id;
  planning.state = core::RobotState::kPlanning;
  ASSERT_TRUE(robot_->Publish(planning).ok());
  idl::RobotStatus halted = planning;
  halted.state = core::RobotState::kHalted;
  ASSERT_TRUE(robot_->Publish(halted).ok());
  halted.job_id.clear();  // after its result, which may come later (topics are not ordered)
  ASSERT_TRUE(robot_->Publish(halted).ok());
  dispatcher.Step(0.0);
  EXPECT_TRUE(dropped.empty());
  EXPECT_EQ(Status(jobs_[0].id), "running");
  EXPECT_EQ(dispatcher.pending(), 0u);
}

}  // namespace
}  // namespace gf::orchestrator

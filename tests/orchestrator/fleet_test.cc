// The fleet's logic - registry, routing, expiry, recording - on the in-process fake bus and a
// manual clock: deterministic, no DDS, no sleeps as proof. The same Fleet over real DDS and real
// processes is tested in fleet_process_test.cc.
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include <orchestrator/automatic_operator.h>
#include <orchestrator/fleet.h>
#include <sim/builtin_scenes.h>

#include "../support/fake_bus.h"
#include "../support/manual_clock.h"
#include "../support/queue_views.h"
#include "../support/recording_fleet_log.h"

namespace gf::orchestrator {
namespace {

using gf::testing::FakeBus;

class FleetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto bus = wire_.Join("orchestrator");
    orchestrator_bus_ = bus.get();
    auto fleet = Fleet::Create(std::move(bus), log_, clock_);
    ASSERT_TRUE(fleet.ok()) << fleet.message();
    fleet_ = std::move(*fleet);
  }

  // A started bus speaking as robot `id`.
  std::unique_ptr<FakeBus> Robot(const std::string& id) {
    auto bus = wire_.Join(id);
    EXPECT_TRUE(bus->Start().ok());
    return bus;
  }

  // Announces `robot` (as r1, a sim worker) and gives it job `job_id` on `budget_clock`.
  ::testing::AssertionResult JoinWithJob(idl::Bus& robot, const std::string& job_id,
                                         core::BudgetClock budget_clock = core::BudgetClock::kCpu) {
    idl::WorkerAnnouncement hello;
    hello.backend = "sim";
    if (!robot.Publish(hello).ok()) return ::testing::AssertionFailure() << "cannot announce";
    if (fleet_->Workers().size() != 1) return ::testing::AssertionFailure() << "never joined";
    JobOrder job;
    job.job_id = job_id;
    job.settings.budget_clock = budget_clock;
    if (core::Status s = fleet_->Assign(job, "r1"); !s.ok())
      return ::testing::AssertionFailure() << s.message();
    return ::testing::AssertionSuccess();
  }

  // Announces `robot` as `robot_id` (a sim worker, beside those already there) and gives it job
  // `job_id` (default settings).
  ::testing::AssertionResult JoinAnotherWithJob(idl::Bus& robot, const std::string& robot_id,
                                                const std::string& job_id) {
    idl::WorkerAnnouncement hello;
    hello.backend = "sim";
    if (!robot.Publish(hello).ok()) return ::testing::AssertionFailure() << "cannot announce";
    JobOrder job;
    job.job_id = job_id;
    if (core::Status s = fleet_->Assign(job, robot_id); !s.ok())
      return ::testing::AssertionFailure() << s.message();
    return ::testing::AssertionSuccess();
  }

  idl::GuidanceRequest Request(const std::string& request_id, const std::string& job_id,
                               double time_left_s = 100.0) {
    idl::GuidanceRequest r{};
    r.request_id = request_id;
    r.job_id = job_id;
    r.time_left_s = time_left_s;
    return r;
  }

  gf::testing::ManualClock clock_;
  gf::testing::FakeWire wire_{clock_};
  gf::testing::RecordingFleetLog log_;
  std::unique_ptr<Fleet> fleet_;
  gf::testing::FakeBus* orchestrator_bus_ = nullptr;  // the fleet's own, for what it retires
};

TEST_F(FleetTest, RequestsFromUnknownRobotsAreIgnored) {
  const auto ghost = Robot("ghost");
  ASSERT_TRUE(ghost->Publish(Request("ghost/1", "none")).ok());
  // A robot that never announced itself: nothing reaches the operators or the record.
  EXPECT_FALSE(fleet_->NextRequest("op", 0.0).has_value());
  EXPECT_TRUE(fleet_->Workers().empty());
  EXPECT_FALSE(fleet_->Claim("ghost/1", "op").ok());
  EXPECT_TRUE(log_.created().empty());
}

// An orchestrator that starts after its workers is often handed a worker's status before its
// announcement (DDS orders samples within a topic, not across topics): no intrusion, so nothing is
// refused. A robot that stays unannounced is refused once, after the grace or at shutdown, and
// a flood of invented robots is refused at once beyond what is held.
TEST_F(FleetTest, AStatusBeforeItsAnnouncementIsNotRefusedOneNeverAnnouncedIs) {
  const auto early = Robot("r1");
  const auto never = Robot("r7");
  idl::RobotStatus idle{};
  idle.state = core::RobotState::kIdle;
  ASSERT_TRUE(early->Publish(idle).ok());
  ASSERT_TRUE(never->Publish(idle).ok());
  clock_.Advance(1.0);
  idl::WorkerAnnouncement hello;
  hello.backend = "sim";
  ASSERT_TRUE(early->Publish(hello).ok());
  ASSERT_EQ(fleet_->Workers().size(), 1u);
  EXPECT_TRUE(fleet_->refusals().empty());
  clock_.Advance(UnannouncedSenders::kGraceNs / 1e9);
  ASSERT_TRUE(never->Publish(idle).ok());  // still unannounced: refused, and only once
  auto refused = fleet_->refusals();
  EXPECT_EQ(refused.size(), 1u);
  EXPECT_EQ(refused["unknown_robot"], 1u);

  for (size_t i = 0; i < UnannouncedSenders::kCapacity + 5; ++i)
    ASSERT_TRUE(Robot("x" + std::to_string(i))->Publish(idle).ok());
  EXPECT_EQ(fleet_->refusals()["unknown_robot"], 1u + 5u) << "beyond what is held: at once";
  fleet_->BeginShutdown();  // no announcement is awaited any more: the held are refused
  EXPECT_EQ(fleet_->refusals()["unknown_robot"], 1u + 5u + UnannouncedSenders::kCapacity);
}

// A restarted worker whose old process still lives: the old one, idle, says hello again. Heard,
// it would take the robot's job from the new process; its sequence numbers (from its start) are
// lower, so it is refused while the newer process lives.
TEST_F(FleetTest, AnOlderProcessOfALiveRobotCannotTakeItsJobFromTheNewerOne) {
  const auto old_process = Robot("r1");
  const auto new_process = Robot("r1");  // started later
  idl::WorkerAnnouncement hello;
  hello.backend = "sim";
  hello.pid = 100;
  ASSERT_TRUE(old_process->Publish(hello).ok());
  hello.pid = 200;
  ASSERT_TRUE(new_process->Publish(hello).ok());
  ASSERT_EQ(fleet_->Workers().size(), 1u);
  EXPECT_EQ(fleet_->Workers()[0].pid, 200);
  JobOrder job;
  job.job_id = "j1";
  ASSERT_TRUE(fleet_->Assign(job, "r1").ok());
  hello.pid = 100;
  ASSERT_TRUE(old_process->Publish(hello).ok());  // the old one's periodic hello
  ASSERT_EQ(fleet_->Workers().size(), 1u);
  EXPECT_EQ(fleet_->Workers()[0].pid, 200);
  EXPECT_EQ(fleet_->Workers()[0].job_id, "j1");
  EXPECT_TRUE(fleet_->IdleWorkers().empty());
  EXPECT_EQ(fleet_->refusals()["older_process"], 1u);
  // Once the newer one is lost, a process of the robot is heard again, whichever.
  wire_.Lose("r1");
  ASSERT_TRUE(old_process->Publish(hello).ok());
  EXPECT_EQ(fleet_->Workers()[0].pid, 100);
  EXPECT_TRUE(fleet_->Workers()[0].alive);
}

// A robot halted by its emergency stop takes no job (its worker would hold it until the stop is
// released, while another robot could run it); released, it is idle again.
TEST_F(FleetTest, AHaltedRobotIsNotGivenAJob) {
  const auto robot = Robot("r1");
  idl::WorkerAnnouncement hello;
  hello.backend = "ros2";
  ASSERT_TRUE(robot->Publish(hello).ok());
  ASSERT_EQ(fleet_->IdleWorkers(), std::vector<std::string>{"r1"});
  idl::RobotStatus halted;
  halted.state = core::RobotState::kHalted;
  halted.fault = "emergency stop on /h1/estop";
  ASSERT_TRUE(robot->Publish(halted).ok());
  EXPECT_TRUE(fleet_->IdleWorkers().empty());
  idl::RobotStatus released;
  released.state = core::RobotState::kIdle;
  ASSERT_TRUE(robot->Publish(released).ok());
  EXPECT_EQ(fleet_->IdleWorkers(), std::vector<std::string>{"r1"});
}

TEST_F(FleetTest, AnnouncedRobotsAreRegisteredAndTheirStatesRecorded) {
  const auto robot = Robot("r1");
  ASSERT_TRUE(JoinWithJob(*robot, "j1"));
  EXPECT_TRUE(fleet_->IdleWorkers().empty());
  idl::RobotStatus status{};
  status.job_id = "j1";
  status.state = core::RobotState::kPlanning;
  status.phase = "reach";
  ASSERT_TRUE(robot->Publish(status).ok());
  ASSERT_TRUE(robot->Publish(status).ok());  // the same state again: no new interval
  const auto states = log_.states();
  ASSERT_EQ(states.size(), 1u);
  EXPECT_EQ(states[0].state, "planning");
  EXPECT_EQ(states[0].start_ns, clock_.NowNs());
  ASSERT_EQ(fleet_->Robots().size(), 1u);
  EXPECT_EQ(fleet_->Robots()[0].worker.state, core::RobotState::kPlanning);
}

TEST_F(FleetTest, ARequestStillOpenWhenItsJobEndsIsRecordedAsWithdrawn) {
  const auto robot = Robot("r1");
  const std::string job_id = "j1", request_id = "r1/j1/1";
  ASSERT_TRUE(JoinWithJob(*robot, job_id));
  ASSERT_TRUE(robot->Publish(Request(request_id, job_id)).ok());
  ASSERT_TRUE(fleet_->NextRequest("op", 0.0).has_value());
  // The robot's time runs out while it waits: it sends its result without an answer.
  idl::JobResult result{};
  result.job_id = job_id;
  result.result_json = R"({"success": false})";
  ASSERT_TRUE(robot->Publish(result).ok());
  const auto finished = fleet_->NextEvent(0.0);
  ASSERT_TRUE(finished.has_value());
  EXPECT_TRUE(std::holds_alternative<JobFinished>(*finished));
  EXPECT_FALSE(fleet_->IsOpen(request_id));
  EXPECT_EQ(log_.Withdrawal(request_id), "job finished");
}

TEST_F(FleetTest, ARequestPastTheRobotsWallClockBudgetExpiresAndIsRecorded) {
  const auto robot = Robot("r1");
  const std::string job_id = "j1", request_id = "r1/j1/1";
  ASSERT_TRUE(JoinWithJob(*robot, job_id, core::BudgetClock::kWall));
  ASSERT_TRUE(robot->Publish(Request(request_id, job_id, 0.3)).ok());  // 0.3 s of budget left
  ASSERT_TRUE(fleet_->NextRequest("op", 0.0).has_value());
  clock_.Advance(0.29);
  EXPECT_EQ(gf::testing::OpenRequests(*fleet_).size(), 1u);  // not yet
  clock_.Advance(0.02);
  EXPECT_TRUE(gf::testing::OpenRequests(*fleet_).empty());
  const auto closed = gf::testing::RecentlyClosed(*fleet_);
  ASSERT_EQ(closed.size(), 1u);
  EXPECT_EQ(closed[0].state, operator_queue::RequestState::kExpired);
  const auto late = fleet_->Answer(request_id, "op", OperatorAnswer{true, "", 0, 0});
  EXPECT_FALSE(late.ok());
  EXPECT_NE(late.message().find("expired"), std::string::npos) << late.message();
  EXPECT_EQ(log_.Withdrawal(request_id), "expired: the robot's time ran out");
}

TEST_F(FleetTest, ARobotWhoseClockIsWrongKeepsItsDeadlineAndItsPlaceInTheQueue) {
  // r1's host is an hour behind, r2's an hour ahead; r1 asks first.
  const auto r1 = Robot("r1");
  const auto r2 = Robot("r2");
  r1->SkewClock(-3600 * 1'000'000'000LL);
  r2->SkewClock(3600 * 1'000'000'000LL);
  idl::WorkerAnnouncement hello;
  hello.backend = "sim";
  ASSERT_TRUE(r1->Publish(hello).ok());
  ASSERT_TRUE(r2->Publish(hello).ok());
  for (const char* robot : {"r1", "r2"}) {
    JobOrder job;
    job.job_id = std::string("j-") + robot;
    job.settings.budget_clock = core::BudgetClock::kWall;
    ASSERT_TRUE(fleet_->Assign(job, robot).ok());
  }
  ASSERT_TRUE(r1->Publish(Request("r1/j-r1/1", "j-r1", 10.0)).ok());
  clock_.Advance(0.5);
  ASSERT_TRUE(r2->Publish(Request("r2/j-r2/1", "j-r2", 10.0)).ok());
  // First come, first served, whatever the stamps say; and neither expired on arrival (r1's
  // stamp + 10 s lies an hour in the past).
  const auto open = gf::testing::OpenRequests(*fleet_);
  ASSERT_EQ(open.size(), 2u);
  EXPECT_EQ(open[0].request_id, "r1/j-r1/1");
  clock_.Advance(9.4);
  EXPECT_EQ(gf::testing::OpenRequests(*fleet_).size(), 2u);
  clock_.Advance(0.2);  // 10.1 s after r1 asked: its budget, on the orchestrator's clock, is out
  const auto left = gf::testing::OpenRequests(*fleet_);
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0].request_id, "r2/j-r2/1");
}

TEST_F(FleetTest, ACpuClockBudgetDoesNotRunWhileTheRobotWaits) {
  const auto robot = Robot("r1");
  ASSERT_TRUE(JoinWithJob(*robot, "j1", core::BudgetClock::kCpu));
  ASSERT_TRUE(robot->Publish(Request("r1/j1/1", "j1", 0.3)).ok());
  clock_.Advance(3600.0);
  EXPECT_EQ(gf::testing::OpenRequests(*fleet_).size(), 1u);
}

TEST_F(FleetTest, AnswersAreCheckedAgainstTheScenesAndDeliveredToTheirRobot) {
  std::vector<idl::GuidanceAnswer> delivered;
  auto robot = wire_.Join("r1");
  robot->Subscribe([&](const idl::GuidanceAnswer& a) { delivered.push_back(a); });
  ASSERT_TRUE(robot->Start().ok());
  idl::WorkerAnnouncement hello;
  ASSERT_TRUE(robot->Publish(hello).ok());
  JobOrder job;
  job.job_id = "j1";
  auto scene = sim::LoadSceneSpec("builtin:paper-s1");
  ASSERT_TRUE(scene.ok()) << scene.message();
  job.scene = *scene;
  std::string goal_name;
  for (const auto& o : job.scene.objects) {
    if (o.goal) goal_name = o.name;
  }
  ASSERT_TRUE(fleet_->Assign(job, "r1").ok());
  ASSERT_TRUE(robot->Publish(Request("r1/j1/1", "j1")).ok());
  EXPECT_FALSE(fleet_->Answer("r1/j1/1", "op", {false, "nothing", 1.5, 0.0}).ok());
  const auto goal = fleet_->Answer("r1/j1/1", "op", {false, goal_name, 1.5, 0.0});
  EXPECT_NE(goal.message().find("is the goal"), std::string::npos) << goal.message();
  EXPECT_TRUE(delivered.empty());
  ASSERT_TRUE(fleet_->Answer("r1/j1/1", "op", {true, "", 0, 0}).ok());
  ASSERT_EQ(delivered.size(), 1u);
  EXPECT_EQ(delivered[0].request_id, "r1/j1/1");
  EXPECT_TRUE(delivered[0].reach);
  EXPECT_EQ(log_.answers().at("r1/j1/1"), R"({"reach":true})");
  EXPECT_FALSE(fleet_->Answer("r1/j1/1", "op", {true, "", 0, 0}).ok());  // answered once
}

TEST_F(FleetTest, ARobotWithdrawsOnlyItsOwnRequestAndTheAnswerCarriesTheOperatorsTime) {
  std::vector<idl::GuidanceAnswer> delivered;
  auto robot = wire_.Join("r1");
  robot->Subscribe([&](const idl::GuidanceAnswer& a) { delivered.push_back(a); });
  ASSERT_TRUE(robot->Start().ok());
  ASSERT_TRUE(JoinWithJob(*robot, "j1"));
  ASSERT_TRUE(robot->Publish(Request("r1/j1/1", "j1")).ok());
  ASSERT_TRUE(robot->Publish(Request("r1/j1/2", "j1")).ok());
  // Another process speaking as r2 cannot withdraw r1's request.
  const auto intruder = Robot("r2");
  idl::RequestWithdrawal forged{};
  forged.request_id = "r1/j1/1";
  forged.reason = "forged";
  ASSERT_TRUE(intruder->Publish(forged).ok());
  EXPECT_TRUE(fleet_->IsOpen("r1/j1/1"));
  EXPECT_EQ(log_.Withdrawal("r1/j1/1"), "(none)");
  // r1 itself can: it found the reach on its own.
  idl::RequestWithdrawal own{};
  own.request_id = "r1/j1/1";
  own.reason = "solved on its own: an exact reach was found";
  ASSERT_TRUE(robot->Publish(own).ok());
  EXPECT_FALSE(fleet_->IsOpen("r1/j1/1"));
  EXPECT_EQ(log_.Withdrawal("r1/j1/1"), own.reason);
  EXPECT_FALSE(fleet_->Answer("r1/j1/1", "op", {true, "", 0, 0}).ok());
  const auto closed = gf::testing::RecentlyClosed(*fleet_);
  ASSERT_FALSE(closed.empty());
  EXPECT_EQ(closed[0].end_reason, own.reason);
  // The other request is answered 2.5 s after it was claimed: the answer says so.
  ASSERT_TRUE(fleet_->Claim("r1/j1/2", "op").ok());
  clock_.Advance(2.5);
  ASSERT_TRUE(fleet_->Answer("r1/j1/2", "op", {true, "", 0, 0}).ok());
  ASSERT_EQ(delivered.size(), 1u);
  EXPECT_NEAR(delivered[0].decision_s, 2.5, 1e-9);
}

// Answers are keyed by request id: each one an instance the orchestrator's writer keeps until it is
// retired (idl/bus.h). It retires an answer once its robot reports acting on it, or withdraws the
// request, and all of a robot's at its job's end or its loss, so that nothing grows with the
// fleet's lifetime. A report naming another robot's request retires nothing.
TEST_F(FleetTest, AnAnswerIsRetiredOnceActedOnAndEveryOneAtTheJobsEnd) {
  const auto robot = Robot("r1");
  ASSERT_TRUE(JoinWithJob(*robot, "j1"));
  for (const char* id : {"r1/j1/1", "r1/j1/2", "r1/j1/3"}) {
    ASSERT_TRUE(robot->Publish(Request(id, "j1")).ok());
    ASSERT_TRUE(fleet_->Answer(id, "op", {true, "", 0, 0}).ok());
  }
  EXPECT_EQ(orchestrator_bus_->UnretiredRequests(), 3u);
  idl::ActionReport acted{};
  acted.job_id = "j1";
  acted.request_id = "r1/j1/1";
  acted.action_json = R"({"action": "reach"})";
  ASSERT_TRUE(robot->Publish(acted).ok());
  EXPECT_EQ(orchestrator_bus_->UnretiredRequests(), 2u);
  // Another robot naming r1's request in a report of its own job retires nothing.
  const auto other = Robot("r2");
  idl::WorkerAnnouncement hello;
  ASSERT_TRUE(other->Publish(hello).ok());
  JobOrder job;
  job.job_id = "j2";
  ASSERT_TRUE(fleet_->Assign(job, "r2").ok());
  acted.job_id = "j2";
  acted.request_id = "r1/j1/2";
  ASSERT_TRUE(other->Publish(acted).ok());
  EXPECT_EQ(orchestrator_bus_->UnretiredRequests(), 2u);
  // The job's result retires the rest.
  idl::JobResult done{};
  done.job_id = "j1";
  done.result_json = R"({"success": true})";
  ASSERT_TRUE(robot->Publish(done).ok());
  EXPECT_EQ(orchestrator_bus_->UnretiredRequests(), 0u);
  // A lost worker's too.
  ASSERT_TRUE(other->Publish(Request("r2/j2/1", "j2")).ok());
  ASSERT_TRUE(fleet_->Answer("r2/j2/1", "op", {true, "", 0, 0}).ok());
  EXPECT_EQ(orchestrator_bus_->UnretiredRequests(), 1u);
  wire_.Lose("r2");
  EXPECT_EQ(orchestrator_bus_->UnretiredRequests(), 0u);
}

// What any participant on the domain could once send: reports for robots it is not, requests and
// results for jobs nobody gave it. Each is refused, counted, and changes nothing.
TEST_F(FleetTest, SamplesForJobsTheRobotDoesNotRunAreRefusedCountedAndChangeNothing) {
  const auto robot = Robot("r1");
  ASSERT_TRUE(JoinWithJob(*robot, "j1"));
  const auto intruder = Robot("r2");  // never announced
  idl::ActionReport action{};
  action.job_id = "j1";
  action.request_id = "r1/j1/1";
  action.action_json = R"({"outcome": "succeeded", "planning_time_s": "a lot"})";
  ASSERT_TRUE(intruder->Publish(action).ok());
  ASSERT_TRUE(robot->Publish(Request("r1/j9/1", "j9")).ok());
  idl::JobResult other{};
  other.job_id = "j9";
  other.result_json = R"({"success": true})";
  ASSERT_TRUE(robot->Publish(other).ok());
  idl::RobotStatus status{};
  status.job_id = "j1";
  status.state = core::RobotState::kPlanning;
  ASSERT_TRUE(intruder->Publish(status).ok());
  EXPECT_TRUE(log_.actions().empty());
  EXPECT_FALSE(fleet_->NextRequest("op", 0.0).has_value());
  EXPECT_TRUE(fleet_->IdleWorkers().empty()) << "a result for another job freed the robot";
  EXPECT_EQ(fleet_->refusals().count("unknown_robot"), 0u) << "refused within the grace";
  clock_.Advance(UnannouncedSenders::kGraceNs / 1e9);
  const auto refused = fleet_->refusals();
  EXPECT_EQ(refused.at("not_its_job"), 3u);    // the action, the request, the result
  EXPECT_EQ(refused.at("unknown_robot"), 1u);  // r2's status, once r2 stayed unannounced
  // r1's own report is recorded, even when it arrives after its job's result (the two topics are
  // not ordered with each other); a planning time of the wrong type reads as none.
  idl::JobResult done{};
  done.job_id = "j1";
  done.result_json = R"({"success": true})";
  ASSERT_TRUE(robot->Publish(done).ok());
  ASSERT_TRUE(robot->Publish(action).ok());
  ASSERT_EQ(log_.actions().size(), 1u);
  EXPECT_EQ(log_.actions()[0].planning_time_s, 0.0);
  EXPECT_EQ(fleet_->IdleWorkers(), std::vector<std::string>{"r1"});
}

TEST_F(FleetTest, ALookAheadWaitsBehindWaitingRobotsUntilItsRobotComesToWaitForIt) {
  const auto robot = Robot("r1");
  ASSERT_TRUE(JoinWithJob(*robot, "j1"));
  idl::GuidanceRequest ahead = Request("r1/j1/1", "j1");
  ahead.ahead = true;
  ASSERT_TRUE(robot->Publish(ahead).ok());
  ASSERT_EQ(gf::testing::OpenRequests(*fleet_).size(), 1u);
  EXPECT_TRUE(gf::testing::OpenRequests(*fleet_)[0].ahead);
  // r1 finishes its push and waits: its look-ahead is now an ordinary request.
  idl::RobotStatus waiting{};
  waiting.job_id = "j1";
  waiting.state = core::RobotState::kSpeculating;
  ASSERT_TRUE(robot->Publish(waiting).ok());
  EXPECT_FALSE(gf::testing::OpenRequests(*fleet_)[0].ahead);
}

TEST_F(FleetTest, ALostWorkerRaisesAnEventAndItsRequestsAreWithdrawn) {
  const auto robot = Robot("r1");
  ASSERT_TRUE(JoinWithJob(*robot, "j1"));
  ASSERT_TRUE(robot->Publish(Request("r1/j1/1", "j1")).ok());
  wire_.Lose("r1");
  const auto lost = fleet_->NextEvent(0.0);
  ASSERT_TRUE(lost.has_value());
  ASSERT_TRUE(std::holds_alternative<WorkerLost>(*lost));
  EXPECT_EQ(std::get<WorkerLost>(*lost).job_id, "j1");
  EXPECT_EQ(log_.Withdrawal("r1/j1/1"), "worker lost");
  EXPECT_FALSE(fleet_->IsOpen("r1/j1/1"));
  // While shutting down, a leaving worker is stopping, not lost.
  ASSERT_TRUE(robot->Publish(idl::WorkerAnnouncement{}).ok());
  fleet_->BeginShutdown();
  wire_.Lose("r1");
  EXPECT_FALSE(fleet_->NextEvent(0.0).has_value());
}

TEST_F(FleetTest, AWorkerSayingHelloAgainKeepsItsJobAndALostOneRejoins) {
  const auto robot = Robot("r1");
  ASSERT_TRUE(JoinWithJob(*robot, "j1"));
  idl::WorkerAnnouncement hello;
  hello.backend = "sim";
  // The same worker process announcing again (its hello while it was idle crossed the job): its
  // job stays.
  ASSERT_TRUE(robot->Publish(hello).ok());
  ASSERT_EQ(fleet_->Workers().size(), 1u);
  EXPECT_EQ(fleet_->Workers()[0].job_id, "j1");
  EXPECT_TRUE(fleet_->IdleWorkers().empty());
  // Lost (its link cut): the job is given up; its hello after the link is back brings it back idle.
  wire_.Lose("r1");
  ASSERT_TRUE(fleet_->NextEvent(0.0).has_value());
  EXPECT_TRUE(fleet_->IdleWorkers().empty());
  ASSERT_TRUE(robot->Publish(hello).ok());
  EXPECT_EQ(fleet_->IdleWorkers(), std::vector<std::string>{"r1"});
  // A new process under the same robot id (another pid) replaces the old one.
  JobOrder job;
  job.job_id = "j2";
  ASSERT_TRUE(fleet_->Assign(job, "r1").ok());
  hello.pid = 4242;
  ASSERT_TRUE(robot->Publish(hello).ok());
  EXPECT_EQ(fleet_->IdleWorkers(), std::vector<std::string>{"r1"});
}

TEST_F(FleetTest, WaitingForWorkersEndsOnAStopRequest) {
  std::atomic<bool> stop{false};
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    stop = true;
  });
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(fleet_->WaitForWorkers(1, 600.0, stop));
  stopper.join();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  const auto robot = Robot("r1");
  ASSERT_TRUE(robot->Publish(idl::WorkerAnnouncement{}).ok());
  EXPECT_TRUE(fleet_->WaitForWorkers(1, 0.0, stop));  // already there: no wait, even when stopping
}

// Two automatic operators on one fleet, twelve requests from one robot: each request is answered
// exactly once. Delivery on the fake wire is synchronous, so once both operators have stopped
// every answer they sent has arrived: a duplicate would be counted.
TEST_F(FleetTest, TwoOperatorsSharingTheQueueAnswerEachRequestOnce) {
  std::mutex mutex;
  std::map<std::string, int> answers;
  auto robot = wire_.Join("r1");
  robot->Subscribe([&](const idl::GuidanceAnswer& a) {  // handlers go before Start
    std::lock_guard<std::mutex> lock(mutex);
    ++answers[a.request_id];
  });
  ASSERT_TRUE(robot->Start().ok());
  ASSERT_TRUE(JoinWithJob(*robot, "j1"));
  auto reach = [](const operator_queue::Request&) -> core::Result<AutomaticDecision> {
    return AutomaticDecision{OperatorAnswer{true, "", 0, 0}, 0.01};
  };
  int answered = 0;
  {
    AutomaticOperator a(*fleet_, "op-a", reach, 0.0), b(*fleet_, "op-b", reach, 0.0);
    for (int i = 0; i < 12; ++i) {
      ASSERT_TRUE(robot->Publish(Request("r1/j1/" + std::to_string(i), "j1")).ok());
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (a.answered() + b.answered() < 12 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    // Every request is closed now: neither operator can find another to answer.
    EXPECT_TRUE(gf::testing::OpenRequests(*fleet_).empty());
    // Leaving the scope stops and joins both operators.
    answered = a.answered() + b.answered();
  }
  EXPECT_EQ(answered, 12);
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(answers.size(), 12u);
  for (const auto& [id, n] : answers) EXPECT_EQ(n, 1) << id;
}

// A request that replaces its robot's look-ahead (in the same job) takes the look-ahead's place in
// the queue; one that names another robot's request keeps its own.
TEST_F(FleetTest, AReplacementTakesItsLookAheadsPlaceInTheQueue) {
  auto r1 = Robot("r1");
  auto r2 = Robot("r2");
  ASSERT_TRUE(JoinWithJob(*r1, "j1"));
  ASSERT_TRUE(JoinAnotherWithJob(*r2, "r2", "j2"));
  idl::GuidanceRequest ahead = Request("r1/j1/1", "j1");
  ahead.ahead = true;
  ASSERT_TRUE(r1->Publish(ahead).ok());
  clock_.Advance(1.0);
  ASSERT_TRUE(r2->Publish(Request("r2/j2/1", "j2")).ok());
  clock_.Advance(1.0);
  idl::RequestWithdrawal withdrawal;
  withdrawal.request_id = "r1/j1/1";
  withdrawal.reason = "replaced";
  ASSERT_TRUE(r1->Publish(withdrawal).ok());
  idl::GuidanceRequest replacement = Request("r1/j1/2", "j1");
  replacement.replaces = "r1/j1/1";
  ASSERT_TRUE(r1->Publish(replacement).ok());
  idl::GuidanceRequest pretender = Request("r2/j2/2", "j2");
  pretender.replaces = "r1/j1/1";  // not its own: no place taken
  ASSERT_TRUE(r2->Publish(pretender).ok());
  std::vector<std::string> order;
  for (const auto& r : gf::testing::OpenRequests(*fleet_)) order.push_back(r.request_id);
  EXPECT_EQ(order, (std::vector<std::string>{"r1/j1/2", "r2/j2/1", "r2/j2/2"}));
  // Its own time is still when it was asked: the record's waits do not grow.
  const auto replaced = gf::testing::OpenRequests(*fleet_).front();
  EXPECT_EQ(replaced.created_ns - replaced.replaced_created_ns, 2'000'000'000);
}

// An operator thinking on a look-ahead gives it back when another robot comes to wait, serves
// that robot, and then finishes the look-ahead on the decision it had, thinking only the rest.
TEST_F(FleetTest, AnAutomaticOperatorGivesALookAheadBackForARobotThatWaits) {
  std::mutex mutex;
  std::vector<std::string> answered_in_order;
  auto watch = [&](idl::Bus& robot, const std::string& robot_id) {
    robot.Subscribe([&, robot_id](const idl::GuidanceAnswer& a) {
      if (a.header.robot_id != robot_id) return;  // every robot hears every answer
      std::lock_guard<std::mutex> lock(mutex);
      answered_in_order.push_back(a.request_id);
    });
  };
  auto r1 = wire_.Join("r1");
  auto r2 = wire_.Join("r2");
  watch(*r1, "r1");
  watch(*r2, "r2");
  ASSERT_TRUE(r1->Start().ok());
  ASSERT_TRUE(r2->Start().ok());
  ASSERT_TRUE(JoinWithJob(*r1, "j1"));
  ASSERT_TRUE(JoinAnotherWithJob(*r2, "r2", "j2"));

  constexpr double kLookAheadThink_s = 1.5;
  std::atomic<int> decisions{0};
  auto decide = [&](const operator_queue::Request& r) -> core::Result<AutomaticDecision> {
    ++decisions;
    return AutomaticDecision{OperatorAnswer{true, "", 0, 0}, r.ahead ? kLookAheadThink_s : 0.05};
  };
  auto answered = [&](size_t n) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < deadline) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (answered_in_order.size() >= n) return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  };
  {
    AutomaticOperator op(*fleet_, "op", decide, 0.0);
    idl::GuidanceRequest ahead = Request("r1/j1/1", "j1");
    ahead.ahead = true;
    ASSERT_TRUE(r1->Publish(ahead).ok());
    const auto claimed_by = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (fleet_->Queue({}).counts.claimed == 0 && std::chrono::steady_clock::now() < claimed_by) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_EQ(fleet_->Queue({}).counts.claimed, 1u);
    const auto claimed_at = std::chrono::steady_clock::now();
    // Two thirds into the look-ahead's thinking, the other robot comes to wait.
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    ASSERT_TRUE(r2->Publish(Request("r2/j2/1", "j2")).ok());
    ASSERT_TRUE(answered(2));
    const double lookahead_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - claimed_at).count();
    EXPECT_EQ(op.given_back(), 1);
    EXPECT_EQ(op.answered(), 2);
    // Taken up again, the look-ahead took the rest of its thinking (about 1.65 s from the claim
    // in all), not all of it once more (2.65 s).
    EXPECT_LT(lookahead_s, kLookAheadThink_s + 0.7);
    EXPECT_GE(op.given_back_s(), 0.9);
  }
  // The record keeps op's thinking on the look-ahead before giving it back as an unanswered claim.
  const auto claims = log_.unanswered_claims();
  ASSERT_EQ(claims.size(), 1u);
  EXPECT_EQ(claims[0].request_id, "r1/j1/1");
  EXPECT_EQ(claims[0].operator_id, "op");
  EXPECT_EQ(claims[0].why, "given_back");
  EXPECT_LE(claims[0].claimed_ns, claims[0].released_ns);  // the fleet's clock is a fake here
  EXPECT_EQ(decisions.load(), 2);  // one decision a request: the look-ahead's was kept
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(answered_in_order, (std::vector<std::string>{"r2/j2/1", "r1/j1/1"}));
}

// A decision that throws (on an observation from the wire, say) is answered as one that cannot
// be decided; the operator's thread goes on to the next request instead of ending the process.
TEST_F(FleetTest, AnAutomaticOperatorWhoseDecisionThrowsGoesOn) {
  std::vector<idl::GuidanceAnswer> delivered;
  std::mutex mutex;
  auto robot = wire_.Join("r1");
  robot->Subscribe([&](const idl::GuidanceAnswer& a) {
    std::lock_guard<std::mutex> lock(mutex);
    delivered.push_back(a);
  });
  ASSERT_TRUE(robot->Start().ok());
  ASSERT_TRUE(JoinWithJob(*robot, "j1"));
  auto throws = [](const operator_queue::Request& r) -> core::Result<AutomaticDecision> {
    if (r.request_id == "r1/j1/1") throw std::runtime_error("a malformed observation");
    return AutomaticDecision{OperatorAnswer{true, "", 0.0, 0.0}, 0.0};
  };
  {
    AutomaticOperator op(*fleet_, "op", throws, 0.0);
    ASSERT_TRUE(robot->Publish(Request("r1/j1/1", "j1")).ok());
    ASSERT_TRUE(robot->Publish(Request("r1/j1/2", "j1")).ok());
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (op.answered() < 2 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_EQ(op.answered(), 2);
  }
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_EQ(delivered.size(), 2u);
  EXPECT_EQ(delivered[0].request_id, "r1/j1/1");
  EXPECT_TRUE(delivered[0].reach);  // the one that could not be decided: reach, as on an error
}

}  // namespace
}  // namespace gf::orchestrator

#include <chrono>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>
#include <unistd.h>

#include <analytics/database.h>
#include <orchestrator/automatic_operator.h>
#include <orchestrator/fleet.h>

#include "../support/dds_domain.h"

namespace gf::orchestrator {
namespace {

namespace fs = std::filesystem;

// A fleet on a DDS domain of its own, recording to a database file of the test's own.
class FleetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto recorder = analytics::Recorder::Open(db_);
    ASSERT_TRUE(recorder.ok()) << recorder.message();
    recorder_ = std::move(*recorder);
    auto fleet = Fleet::Create(dds_, *recorder_);
    ASSERT_TRUE(fleet.ok()) << fleet.message();
    fleet_ = std::move(*fleet);
  }

  void TearDown() override {
    fleet_.reset();
    recorder_.reset();
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(db_.string() + suffix);
  }

  // A started participant speaking as robot `id`, once the fleet reads `topic`; null on failure.
  std::unique_ptr<idl::Bus> Robot(const std::string& id, idl::Topic topic) {
    auto bus = idl::Bus::Create(dds_, id);
    if (!bus.ok() || !(*bus)->Start().ok() || !(*bus)->WaitForReaders(topic, 1, 10.0)) return {};
    return std::move(*bus);
  }

  // Announces `robot` (as r1, a sim worker) and gives it job `job_id` on `budget_clock`.
  ::testing::AssertionResult JoinWithJob(idl::Bus& robot, const std::string& job_id,
                                         const std::string& budget_clock = "") {
    idl::WorkerAnnouncement hello;
    hello.backend = "sim";
    if (!robot.Publish(hello).ok()) return ::testing::AssertionFailure() << "cannot announce";
    if (!fleet_->WaitForWorkers(1, 10.0)) return ::testing::AssertionFailure() << "never joined";
    JobOrder job;
    job.job_id = job_id;
    job.settings.budget_clock = budget_clock;
    if (core::Status s = fleet_->Assign(job, "r1"); !s.ok())
      return ::testing::AssertionFailure() << s.message();
    return ::testing::AssertionSuccess();
  }

  // The recorded reason why `request_id` left the queue unanswered; "(none)" if it did not.
  std::string RecordedWithdrawal(const std::string& request_id) {
    recorder_->Flush();
    auto read = analytics::Database::Open(db_);
    if (!read.ok()) return read.message();
    const auto rows = (*read)->Query(
        "SELECT withdraw_reason FROM guidance_requests WHERE request_id = ? AND "
        "withdrawn_ns IS NOT NULL AND answered_ns IS NULL",
        {request_id});
    if (!rows.ok() || rows->size() != 1) return "(none)";
    return analytics::AsText((*rows)[0][0]);
  }

  const fs::path db_ = fs::temp_directory_path() /
                       ("gf_fleet_" + std::to_string(getpid()) + "_" +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".db");
  const idl::DdsOptions dds_{gf::testing::ExclusiveDomain(), ""};
  std::unique_ptr<analytics::Recorder> recorder_;
  std::unique_ptr<Fleet> fleet_;
};

TEST_F(FleetTest, RequestsFromUnknownRobotsAreIgnored) {
  const auto ghost = Robot("ghost", idl::Topic::kGuidanceRequest);
  ASSERT_TRUE(ghost);
  idl::GuidanceRequest r;
  r.request_id = "ghost/1";
  r.job_id = "none";
  ASSERT_TRUE(ghost->Publish(r).ok());
  // A robot that never announced itself: nothing reaches the operators.
  EXPECT_FALSE(fleet_->NextRequest("op", 1.0).has_value());
  EXPECT_TRUE(fleet_->Workers().empty());
  EXPECT_FALSE(fleet_->Claim("ghost/1", "op").ok());
}

TEST_F(FleetTest, ARequestStillOpenWhenItsJobEndsIsRecordedAsWithdrawn) {
  const auto robot = Robot("r1", idl::Topic::kWorkerAnnouncement);
  ASSERT_TRUE(robot);
  // (Named strings: GCC 12 warns falsely about short literals assigned into the message structs.)
  const std::string job_id = "j1", request_id = "r1/j1/1";
  ASSERT_TRUE(JoinWithJob(*robot, job_id));
  idl::GuidanceRequest request{};
  request.request_id = request_id;
  request.job_id = job_id;
  ASSERT_TRUE(robot->Publish(request).ok());
  ASSERT_TRUE(fleet_->NextRequest("op", 10.0).has_value());
  // The robot's time runs out while it waits: it sends its result without an answer.
  idl::JobResult result{};
  result.job_id = job_id;
  result.result_json = R"({"success": false})";
  ASSERT_TRUE(robot->Publish(result).ok());
  const auto finished = fleet_->NextEvent(10.0);
  ASSERT_TRUE(finished.has_value());
  EXPECT_TRUE(std::holds_alternative<JobFinished>(*finished));
  EXPECT_FALSE(fleet_->IsOpen(request_id));
  EXPECT_EQ(RecordedWithdrawal(request_id), "job finished");
}

TEST_F(FleetTest, ARequestPastTheRobotsWallClockBudgetExpiresAndIsRecorded) {
  const auto robot = Robot("r1", idl::Topic::kWorkerAnnouncement);
  ASSERT_TRUE(robot);
  const std::string job_id = "j1", request_id = "r1/j1/1";
  ASSERT_TRUE(JoinWithJob(*robot, job_id, "wall"));
  idl::GuidanceRequest request{};
  request.request_id = request_id;
  request.job_id = job_id;
  request.time_left_s = 0.3;  // the robot has 0.3 s of its budget left
  ASSERT_TRUE(robot->Publish(request).ok());
  ASSERT_TRUE(fleet_->NextRequest("op", 10.0).has_value());
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_TRUE(fleet_->OpenRequests().empty());
  const auto closed = fleet_->RecentlyClosed();
  ASSERT_EQ(closed.size(), 1u);
  EXPECT_EQ(closed[0].state, operator_queue::RequestState::kExpired);
  const auto late = fleet_->Answer(request_id, "op", OperatorAnswer{true, "", 0, 0});
  EXPECT_FALSE(late.ok());
  EXPECT_NE(late.message().find("expired"), std::string::npos) << late.message();
  EXPECT_EQ(RecordedWithdrawal(request_id), "expired: the robot's time ran out");
}

// Two automatic operators on one fleet, twelve requests from one robot: each request is answered
// exactly once, over the real wire.
TEST_F(FleetTest, TwoOperatorsSharingTheQueueAnswerEachRequestOnce) {
  std::mutex mutex;
  std::map<std::string, int> answers;
  auto bus = idl::Bus::Create(dds_, "r1");
  ASSERT_TRUE(bus.ok()) << bus.message();
  std::unique_ptr<idl::Bus> robot = std::move(*bus);
  robot->Subscribe([&](const idl::GuidanceAnswer& a) {  // handlers go before Start
    std::lock_guard<std::mutex> lock(mutex);
    ++answers[a.request_id];
  });
  ASSERT_TRUE(robot->Start().ok());
  ASSERT_TRUE(robot->WaitForReaders(idl::Topic::kWorkerAnnouncement, 1, 10.0));
  const std::string job_id = "j1";
  ASSERT_TRUE(JoinWithJob(*robot, job_id));
  auto reach = [](const operator_queue::Request&) -> core::Result<AutomaticDecision> {
    return AutomaticDecision{OperatorAnswer{true, "", 0, 0}, 0.05};
  };
  {
    AutomaticOperator a(*fleet_, "op-a", reach, 0.0), b(*fleet_, "op-b", reach, 0.0);
    for (int i = 0; i < 12; ++i) {
      idl::GuidanceRequest request{};
      request.request_id = "r1/j1/" + std::to_string(i);
      request.job_id = job_id;
      request.time_left_s = 100.0;
      ASSERT_TRUE(robot->Publish(request).ok());
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < deadline) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (answers.size() == 12) break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // room for a duplicate
    EXPECT_EQ(a.answered() + b.answered(), 12);
  }
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(answers.size(), 12u);
  for (const auto& [id, n] : answers) EXPECT_EQ(n, 1) << id;
}

}  // namespace
}  // namespace gf::orchestrator

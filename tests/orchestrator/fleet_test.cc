#include <filesystem>

#include <gtest/gtest.h>
#include <unistd.h>

#include <analytics/database.h>
#include <orchestrator/fleet.h>

#include "../support/dds_domain.h"

namespace gf::orchestrator {
namespace {

namespace fs = std::filesystem;

// A database file of the test's own, removed with its WAL files at the end of the scope.
struct TempDb {
  fs::path path = fs::temp_directory_path() /
                  ("gf_fleet_" + std::to_string(getpid()) + "_" +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".db");
  ~TempDb() {
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path.string() + suffix);
  }
};

TEST(FleetTest, RequestsFromUnknownRobotsAreIgnored) {
  const TempDb db;
  {
    auto recorder = analytics::Recorder::Open(db.path);
    ASSERT_TRUE(recorder.ok());
    const idl::DdsOptions dds{gf::testing::ExclusiveDomain(), ""};
    auto fleet = Fleet::Create(dds, **recorder);
    ASSERT_TRUE(fleet.ok()) << fleet.message();
    auto ghost = idl::Bus::Create(dds, "ghost");
    ASSERT_TRUE(ghost.ok());
    ASSERT_TRUE((*ghost)->Start().ok());
    ASSERT_TRUE((*ghost)->WaitForReaders(idl::Topic::kGuidanceRequest, 1, 10.0));
    idl::GuidanceRequest r;
    r.request_id = "ghost/1";
    r.job_id = "none";
    ASSERT_TRUE((*ghost)->Publish(r).ok());
    // A robot that never announced itself: nothing reaches the operators.
    EXPECT_FALSE((*fleet)->NextRequest("op", 1.0).has_value());
    EXPECT_TRUE((*fleet)->Workers().empty());
    EXPECT_FALSE((*fleet)->Claim("ghost/1", "op").ok());
  }
}

TEST(FleetTest, ARequestStillOpenWhenItsJobEndsIsRecordedAsWithdrawn) {
  const TempDb db;
  auto recorder = analytics::Recorder::Open(db.path);
  ASSERT_TRUE(recorder.ok());
  const idl::DdsOptions dds{gf::testing::ExclusiveDomain(), ""};
  auto fleet = Fleet::Create(dds, **recorder);
  ASSERT_TRUE(fleet.ok()) << fleet.message();
  auto robot = idl::Bus::Create(dds, "r1");
  ASSERT_TRUE(robot.ok());
  ASSERT_TRUE((*robot)->Start().ok());
  ASSERT_TRUE((*robot)->WaitForReaders(idl::Topic::kWorkerAnnouncement, 1, 10.0));
  idl::WorkerAnnouncement hello;
  hello.backend = "sim";
  ASSERT_TRUE((*robot)->Publish(hello).ok());
  ASSERT_TRUE((*fleet)->WaitForWorkers(1, 10.0));

  // (Named strings: GCC 12 warns falsely about short literals assigned into the message structs.)
  const std::string job_id = "j1", request_id = "r1/j1/1";
  JobOrder job;
  job.job_id = job_id;
  ASSERT_TRUE((*fleet)->Assign(job, "r1").ok());
  idl::GuidanceRequest request{};
  request.request_id = request_id;
  request.job_id = job_id;
  ASSERT_TRUE((*robot)->Publish(request).ok());
  ASSERT_TRUE((*fleet)->NextRequest("op", 10.0).has_value());
  // The robot's time runs out while it waits: it sends its result without an answer.
  idl::JobResult result{};
  result.job_id = job_id;
  result.result_json = R"({"success": false})";
  ASSERT_TRUE((*robot)->Publish(result).ok());
  const auto finished = (*fleet)->NextEvent(10.0);
  ASSERT_TRUE(finished.has_value());
  EXPECT_TRUE(std::holds_alternative<JobFinished>(*finished));
  EXPECT_FALSE((*fleet)->IsOpen("r1/j1/1"));
  (*recorder)->Flush();

  auto read = analytics::Database::Open(db.path);
  ASSERT_TRUE(read.ok());
  const auto rows = (*read)->Query(
      "SELECT withdraw_reason FROM guidance_requests WHERE request_id = 'r1/j1/1' AND "
      "withdrawn_ns IS NOT NULL");
  ASSERT_TRUE(rows.ok());
  ASSERT_EQ(rows->size(), 1u);
  EXPECT_EQ(std::get<std::string>((*rows)[0][0]), "job finished");
}

}  // namespace
}  // namespace gf::orchestrator

// The ledger over a real SQLite file: results are recorded with their status, and a result that
// is not what a worker sends is refused with the reason - never thrown - leaving the job as it was.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <analytics/database.h>
#include <orchestrator/ledger.h>

#include "../support/manual_clock.h"
#include "../support/scratch_dir.h"
#include "job_status.h"

namespace gf::orchestrator {
namespace {

using ::testing::HasSubstr;

class LedgerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto ledger = Ledger::Open(dir_ / "fleet.db", clock_);
    ASSERT_TRUE(ledger.ok()) << ledger.message();
    ledger_ = std::move(ledger).value();
    jobs_ = ExpandJobs(experiment_);
    auto id = ledger_->Begin(experiment_, jobs_, false);
    ASSERT_TRUE(id.ok()) << id.message();
    experiment_id_ = *id;
    jobs_[0].attempts = 1;
    ASSERT_TRUE(ledger_->MarkRunning(jobs_[0], "r1").ok());
  }
  std::string Status(const std::string& job_id) {
    return gf::testing::JobStatus(*ledger_, experiment_id_, job_id);
  }

  gf::testing::ScratchDir dir_{"gf_ledger"};
  gf::testing::ManualClock clock_;
  const Experiment experiment_ = DefaultExperiment();
  std::vector<JobSpec> jobs_;
  std::unique_ptr<Ledger> ledger_;
  int64_t experiment_id_ = 0;
};

TEST_F(LedgerTest, AMalformedResultIsRefusedAndTheJobStaysAsItWas) {
  for (const char* bad : {R"({"success": "yes"})", R"({"planning_time_s": "long"})",
                          R"({"planning_calls": [{"duration_s": "x"}]})", "[1, 2]", "{nope",
                          // counts that do not convert to one (1e300 was undefined behaviour)
                          R"({"actions_proposed": 1e300})", R"({"actions_succeeded": -1})",
                          R"({"actions_proposed": 2.5})"}) {
    const core::Status s = ledger_->MarkDone(jobs_[0], "r1", bad, std::nullopt);
    EXPECT_FALSE(s.ok()) << bad;
    EXPECT_THAT(s.message(), HasSubstr("job " + jobs_[0].id)) << bad;
    EXPECT_EQ(Status(jobs_[0].id), "running") << bad;
  }
}

TEST_F(LedgerTest, AResultIsRecordedWithTheOperatorsTimeAndTheJobIsDone) {
  ASSERT_TRUE(ledger_
                  ->MarkDone(jobs_[0], "r1",
                             R"({"success": true, "planning_time_s": 12.5, "guidance_time_s": 3})",
                             7.0)
                  .ok());
  EXPECT_EQ(Status(jobs_[0].id), "done");
  auto summary = Summarize(ledger_->store(), experiment_id_);
  ASSERT_TRUE(summary.ok()) << summary.message();
  ASSERT_EQ(summary->size(), 1u);
  EXPECT_EQ((*summary)[0].successes, 1);
  EXPECT_DOUBLE_EQ((*summary)[0].guidance_s[0], 7.0);  // the operators' time, not the robot's
  EXPECT_DOUBLE_EQ((*summary)[0].planning_s[0], 12.5);
}

}  // namespace
}  // namespace gf::orchestrator

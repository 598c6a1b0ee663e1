// Workloads drawn from recorded runs: the scripts' work times, the operators' times, and the
// Olsen & Wood figures over them.
#include <capacity/workload.h>
#include <gtest/gtest.h>

namespace gf::capacity {
namespace {

constexpr int64_t kS = 1'000'000'000;

analytics::RunRecord Finished(const std::string& job, int64_t assigned_s, int64_t finished_s,
                              bool success) {
  analytics::RunRecord r;
  r.job_id = job;
  r.condition = "c";
  r.assigned_ns = assigned_s * kS;
  r.finished_ns = finished_s * kS;
  r.success = success;
  return r;
}

analytics::RequestTimesRecord Asked(const std::string& job, const std::string& op, double created,
                                    double claimed, double answered, double delivered) {
  analytics::RequestTimesRecord q;
  q.job_id = job;
  q.robot_id = "r1";
  q.operator_id = op;
  q.created_ns = static_cast<int64_t>(created * kS);
  q.claimed_ns = static_cast<int64_t>(claimed * kS);
  q.answered_ns = static_cast<int64_t>(answered * kS);
  q.ended_ns = static_cast<int64_t>(delivered * kS);
  return q;
}

TEST(WorkloadTest, ARunsScriptIsItsWorkBetweenAnswersAndRequests) {
  // Assigned at 100, asks at 110 (claimed 111, answered 113, delivered 113.5), asks at 120
  // (claimed 120, answered 122, delivered 122), finishes at 150.
  const auto w = WorkloadFromRecords(
      {Finished("j1", 100, 150, true)},
      {Asked("j1", "o1", 110, 111, 113, 113.5), Asked("j1", "o1", 120, 120, 122, 122)}, "test");
  ASSERT_TRUE(w.ok()) << w.message();
  ASSERT_EQ(w->runs.size(), 1u);
  ASSERT_EQ(w->runs[0].work_s.size(), 3u);
  EXPECT_DOUBLE_EQ(w->runs[0].work_s[0], 10.0);
  EXPECT_DOUBLE_EQ(w->runs[0].work_s[1], 6.5);
  EXPECT_DOUBLE_EQ(w->runs[0].work_s[2], 28.0);
  EXPECT_TRUE(w->runs[0].success);
  // Decisions are claim to answer; pickup is from the later of the request and the operator's
  // previous answer to the claim: 110 to 111, then 120 (the operator was free since 113) to 120.
  EXPECT_EQ(w->decision_s, (std::vector<double>{2.0, 2.0}));
  EXPECT_EQ(w->pickup_s, (std::vector<double>{1.0, 0.0}));
}

TEST(WorkloadTest, UnansweredRequestsAndEarlierAttemptsAreWork) {
  analytics::RequestTimesRecord withdrawn = Asked("j1", "", 110, 0, 0, 0);
  withdrawn.ended_ns = 115 * kS;
  const auto w = WorkloadFromRecords(
      {Finished("j1", 100, 150, false)},
      {Asked("j1", "o1", 50, 51, 52, 52),  // before the run's last assignment: another attempt
       withdrawn, Asked("j1", "o1", 120, 121, 124, 124)},
      "test");
  ASSERT_TRUE(w.ok()) << w.message();
  EXPECT_EQ(w->unanswered_requests, 1);
  ASSERT_EQ(w->runs[0].work_s.size(), 2u);
  EXPECT_DOUBLE_EQ(w->runs[0].work_s[0], 20.0);
  EXPECT_DOUBLE_EQ(w->runs[0].work_s[1], 26.0);
}

TEST(WorkloadTest, RefusesASelectionWithNothingToDraw) {
  EXPECT_FALSE(WorkloadFromRecords({}, {}, "empty").ok());
  // A run that never asked gives no operator times.
  const auto none = WorkloadFromRecords({Finished("j1", 5, 10, true)}, {}, "unguided");
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.message().find("no answered request"), std::string::npos);
}

TEST(WorkloadTest, FanOutIsNeglectPlusInteractionOverInteraction) {
  Workload w;
  w.runs = {RunScript{{10.0, 10.0, 10.0}, true}, RunScript{{20.0, 10.0}, false}};
  w.decision_s = {2.0, 3.0, 4.0};
  w.pickup_s = {1.0, 1.0, 1.0};
  const WorkloadSummary s = Summarize(w);
  EXPECT_EQ(s.runs, 2);
  EXPECT_DOUBLE_EQ(s.requests_per_run, 1.5);
  EXPECT_DOUBLE_EQ(s.work_per_run_s, 30.0);
  EXPECT_DOUBLE_EQ(s.neglect_s, 20.0);     // 60 s of work over 3 requests
  EXPECT_DOUBLE_EQ(s.interaction_s, 4.0);  // 3 s decisions + 1 s pickup
  EXPECT_DOUBLE_EQ(s.fan_out, 6.0);
  EXPECT_DOUBLE_EQ(s.success_rate, 0.5);
}

TEST(WorkloadTest, TheStatedModelIsThePapersIndividualRunsAndSeeded) {
  const Workload a = StatedWorkload(7);
  const Workload b = StatedWorkload(7);
  ASSERT_EQ(a.runs.size(), b.runs.size());
  EXPECT_EQ(a.decision_s, b.decision_s);
  const WorkloadSummary s = Summarize(a);
  // 400 draws of the stated distributions: near the paper's figures.
  EXPECT_NEAR(s.requests_per_run, 4.9, 0.4);
  EXPECT_NEAR(s.work_per_run_s, 122.8, 15.0);
  EXPECT_NEAR(s.interaction_s, 2.8 + 0.5, 0.4);
  EXPECT_NEAR(s.success_rate, 0.7, 0.08);
  EXPECT_NE(StatedWorkload(8).decision_s, a.decision_s);
}

}  // namespace
}  // namespace gf::capacity

// Validation against measured runs: the measured interval, the two predictions, and "within".
#include <capacity/capacity_text.h>
#include <capacity/validation.h>
#include <gtest/gtest.h>

namespace gf::capacity {
namespace {

constexpr int64_t kS = 1'000'000'000;

// A condition of `robots` robots whose runs each work 10 s, ask once, wait `wait_s` (of which the
// operator decides 2 s), and work 10 s more.
void AddCondition(const std::string& name, int robots, int runs, double wait_s,
                  std::vector<analytics::RunRecord>& out_runs,
                  std::vector<analytics::RequestTimesRecord>& out_requests,
                  std::vector<analytics::ConditionInfoRecord>& out_conditions) {
  analytics::ConditionInfoRecord c;
  c.experiment = "e";
  c.condition = name;
  c.robots = robots;
  out_conditions.push_back(c);
  for (int i = 0; i < runs; ++i) {
    const int64_t start = (1000 * static_cast<int64_t>(out_runs.size() + 1)) * kS;
    const double jitter = 0.2 * (i % 3);  // measured runs vary a little
    analytics::RunRecord r;
    r.experiment = "e";
    r.condition = name;
    r.job_id = name + "-" + std::to_string(i);
    r.assigned_ns = start;
    r.finished_ns = start + static_cast<int64_t>((20.0 + wait_s + jitter) * kS);
    r.idle_time_s = wait_s + jitter;
    r.has_time_split = true;
    r.paper_idle_s = wait_s + jitter - 2.0;
    r.success = true;
    out_runs.push_back(r);
    analytics::RequestTimesRecord q;
    q.job_id = r.job_id;
    q.robot_id = "r1";
    q.operator_id = "o1";
    q.created_ns = start + 10 * kS;
    q.answered_ns = q.created_ns + static_cast<int64_t>((wait_s + jitter) * kS);
    q.claimed_ns = q.answered_ns - 2 * kS;
    q.ended_ns = q.answered_ns;
    out_requests.push_back(q);
  }
}

TEST(ValidationTest, PredictionsAreSetBesideTheMeasuredInterval) {
  std::vector<analytics::RunRecord> runs;
  std::vector<analytics::RequestTimesRecord> requests;
  std::vector<analytics::ConditionInfoRecord> conditions;
  // One robot waits only for the 2 s decision; two robots that ask together wait 2 and 4 s (3 s a
  // run); a condition whose measured waits (30 s) no queue of 2 s decisions explains.
  AddCondition("robots-2", 2, 8, 3.0, runs, requests, conditions);
  AddCondition("robots-1", 1, 8, 2.0, runs, requests, conditions);
  AddCondition("slow-2", 2, 8, 30.0, runs, requests, conditions);
  ValidationOptions o;
  o.replications = 20;
  const auto v = Validate(runs, requests, conditions, o);
  ASSERT_TRUE(v.ok()) << v.message();
  EXPECT_EQ(v->fit_condition, "robots-1");  // the fewest robots
  ASSERT_EQ(v->rows.size(), 3u);
  EXPECT_EQ(v->rows[0].condition, "robots-1");
  const ValidationRow& one = v->rows[0];
  EXPECT_NEAR(one.measured_idle_s, 2.2, 0.1);
  EXPECT_LT(one.measured_interval.low, one.measured_idle_s);
  EXPECT_GT(one.measured_interval.high, one.measured_idle_s);
  // Its own runs: waits of 2 s decisions only (the pickup took the rest).
  EXPECT_TRUE(one.self.within) << one.self.idle_per_run_s;
  EXPECT_NEAR(one.measured_paper_idle_s, 0.2, 0.1);
  EXPECT_TRUE(one.self.paper_within) << one.self.paper_idle_per_run_s;
  const ValidationRow& two = v->rows[1];
  EXPECT_EQ(two.robots, 2);
  EXPECT_NEAR(two.fit.idle_per_run_s, 3.0, 0.5);  // drawn from one robot's runs: 2 and 4 s
  const ValidationRow& slow = v->rows[2];
  EXPECT_FALSE(slow.fit.within);  // 30 s measured; 2-robot queues of these decisions wait ~3 s
  const std::string text = ValidationText(*v);
  EXPECT_NE(text.find("within the measured 95% interval"), std::string::npos);
}

TEST(ValidationTest, RefusesWhatItCannotCompare) {
  EXPECT_FALSE(Validate({}, {}, {}, {}).ok());
  analytics::ConditionInfoRecord c;
  c.condition = "c";
  const std::vector<analytics::ConditionInfoRecord> conditions{c};
  EXPECT_FALSE(Validate({}, {}, conditions, {}).ok());
}

}  // namespace
}  // namespace gf::capacity

#include <cmath>
#include <filesystem>
#include <tuple>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <reports/paper_tables.h>
#include <reports/report.h>
#include <reports/report_html.h>
#include <reports/report_json.h>
#include <reports/report_text.h>

namespace gf::reports {
namespace {

namespace fs = std::filesystem;
using analytics::Database;
using analytics::Row;
using ::testing::HasSubstr;

constexpr int64_t kT0 = 1'700'000'000'000'000'000;
int64_t At(double s) { return kT0 + static_cast<int64_t>(std::llround(s * 1e9)); }
constexpr double kMs = 5e-4;  // "to the millisecond"

// A small database built by hand, with every time known (see each table's comment).
class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gf-report-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    auto db = Database::Open(dir_ / "hand.db");
    ASSERT_TRUE(db.ok()) << db.message();
    db_ = std::move(db).value();
    Exec(
        "INSERT INTO experiments (id, name, config, seed, started_ns, finished_ns, status) "
        "VALUES (1, 'exp', '', 1, ?, ?, 'finished')",
        {At(0), At(100)});
    for (const auto& [id, name, robots] :
         {std::tuple{1, "parallel", 2}, std::tuple{2, "individual", 1}}) {
      Exec(
          "INSERT INTO conditions (id, experiment_id, name, robots, guidance, planner, "
          "time_limit_s, push_time_limit_s, budget_clock, operator_kind, policy) "
          "VALUES (?, 1, ?, ?, 'operator', 'rrt', 300, 10, 'wall', 'synthetic', 'fifo')",
          {int64_t{id}, std::string(name), int64_t{robots}});
    }
    // jobs: j1, j2 together (parallel, group 0); j3, j4 one at a time; j5 never finished.
    for (const auto& [id, condition, group, scene, robot, status] :
         {std::tuple{"j1", 1, 0, "s1", "r1", "done"}, std::tuple{"j2", 1, 0, "s2", "r2", "done"},
          std::tuple{"j3", 2, 0, "s1", "r1", "done"}, std::tuple{"j4", 2, 1, "s2", "r1", "done"},
          std::tuple{"j5", 2, 2, "s1", "r1", "interrupted"}}) {
      Exec(
          "INSERT INTO jobs (id, experiment_id, condition_id, group_index, repetition, "
          "scene_name, scene_json, seed, status, robot_id, attempts) "
          "VALUES (?, 1, ?, ?, 0, ?, '{}', 1, ?, ?, 1)",
          {std::string(id), int64_t{condition}, int64_t{group}, std::string(scene),
           std::string(status), std::string(robot)});
    }
    // results: success, failure, planning, guidance, idle, proposed, successful.
    Result("j1", "r1", 1, "", 30, 10, 12, 3, 2);
    Result("j2", "r2", 0, "planning", 40, 20, 25, 5, 1);
    Result("j3", "r1", 1, "", 50, 5, 6, 2, 2);
    Result("j4", "r1", 0, "time_limit", 60, 15, 18, 4, 0);
    // requests (s from the start): created, claimed, answered, delivered | withdrawn.
    Request("q1", "j1", "r1", 1, 2, 4, 4.001, 0);
    Request("q2", "j2", "r2", 3, 4.5, 7.5, 7.5, 0);
    Request("q3", "j1", "r1", 8, 8, 9, 9, 0);
    Request("q4", "j2", "r2", 10, 0, 0, 0, 12);
    // states: r1 plans 0-1, waits 1-4.001, plans -8, waits -9, executes -10; r2 plans 0-3,
    // waits -7.5, plans -10, waits -12.
    State("r1", "j1", "planning", 0, 1);
    State("r1", "j1", "waiting", 1, 4.001);
    State("r1", "j1", "planning", 4.001, 8);
    State("r1", "j1", "waiting", 8, 9);
    State("r1", "j1", "executing", 9, 10);
    State("r2", "j2", "planning", 0, 3);
    State("r2", "j2", "waiting", 3, 7.5);
    State("r2", "j2", "planning", 7.5, 10);
    State("r2", "j2", "waiting", 10, 12);
  }
  void TearDown() override {
    db_.reset();
    fs::remove_all(dir_);
  }
  void Exec(const std::string& sql, const Row& args) {
    ASSERT_TRUE(db_->Execute(sql, args).ok()) << sql;
  }
  void Result(const char* job, const char* robot, int success, const char* failure, double planning,
              double guidance, double idle, int proposed, int successful) {
    Exec(
        "INSERT INTO job_results (job_id, attempt, robot_id, success, failure, planning_time_s, "
        "guidance_time_s, idle_time_s, actions_proposed, actions_succeeded, result_json, "
        "recorded_ns) VALUES (?, 1, ?, ?, ?, ?, ?, ?, ?, ?, '{}', 0)",
        {std::string(job), std::string(robot), int64_t{success},
         *failure ? analytics::Value(std::string(failure)) : analytics::Value(nullptr), planning,
         guidance, idle, int64_t{proposed}, int64_t{successful}});
  }
  void Request(const char* id, const char* job, const char* robot, double created, double claimed,
               double answered, double delivered, double withdrawn) {
    auto t = [](double s) { return s == 0 ? analytics::Value(nullptr) : analytics::Value(At(s)); };
    Exec(
        "INSERT INTO guidance_requests (request_id, job_id, robot_id, created_ns, claimed_ns, "
        "answered_ns, delivered_ns, withdrawn_ns, operator_id) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
        {std::string(id), std::string(job), std::string(robot), At(created), t(claimed),
         t(answered), t(delivered), t(withdrawn),
         answered == 0 ? analytics::Value(nullptr) : analytics::Value(std::string("op"))});
  }
  void State(const char* robot, const char* job, const char* state, double start, double end) {
    Exec(
        "INSERT INTO robot_states (robot_id, job_id, state, start_ns, end_ns) VALUES (?, ?, ?, "
        "?, ?)",
        {std::string(robot), std::string(job), std::string(state), At(start), At(end)});
  }
  Report Build(ReportQuery q = {}) {
    auto r = BuildReport(*db_, q);
    EXPECT_TRUE(r.ok()) << r.message();
    return r.ok() ? *r : Report{};
  }

  fs::path dir_;
  std::unique_ptr<Database> db_;
};

TEST_F(ReportTest, WhereTheTimeWentWithFanOutUtilisationAndThroughput) {
  // The parallel runs' records split their time; the individual ones (written before) do not.
  Exec("UPDATE job_results SET result_json = ? WHERE job_id = 'j1'",
       {std::string(R"({"overlap": {"lookahead": true, "speculate": true, "suggest": false},
         "time_split": {"planning_s": 20, "executing_s": 2, "waiting_s": 6,
         "speculating_s": 5, "idle_s": 1, "paper_idle_s": 3, "operator_s": 3},
         "requests": {"lookaheads_used": 2, "lookaheads_replaced": 1,
         "lookaheads_discarded": 0, "solved_while_waiting": true}})")});
  Exec("UPDATE job_results SET result_json = ? WHERE job_id = 'j2'",
       {std::string(R"({"overlap": {"lookahead": true, "speculate": true, "suggest": false},
         "time_split": {"planning_s": 25, "executing_s": 3, "waiting_s": 6.5,
         "speculating_s": 0, "idle_s": 4, "paper_idle_s": 2, "operator_s": 3},
         "requests": {"lookaheads_used": 0, "lookaheads_replaced": 0,
         "lookaheads_discarded": 1, "solved_while_waiting": false}})")});
  Exec("UPDATE jobs SET assigned_ns = ?, finished_ns = ? WHERE id = 'j1'", {At(0), At(10)});
  Exec("UPDATE jobs SET assigned_ns = ?, finished_ns = ? WHERE id = 'j2'", {At(0), At(12)});
  const nlohmann::ordered_json j = ReportJson(Build());
  ASSERT_EQ(j["time"].size(), 1u);  // the individual runs have no time split
  const auto& t = j["time"][0];
  EXPECT_EQ(t["condition"], "parallel");
  EXPECT_EQ(t["runs"], 2);
  EXPECT_EQ(t["options"], "lookahead speculate");
  EXPECT_NEAR(t["planning_s"]["mean"].get<double>(), 22.5, kMs);
  EXPECT_NEAR(t["executing_s"]["mean"].get<double>(), 2.5, kMs);
  EXPECT_NEAR(t["speculating_s"]["mean"].get<double>(), 2.5, kMs);
  EXPECT_NEAR(t["idle_s"]["mean"].get<double>(), 2.5, kMs);
  EXPECT_NEAR(t["paper_idle_s"]["mean"].get<double>(), 2.5, kMs);
  EXPECT_NEAR(t["operator_s"]["mean"].get<double>(), 3.0, kMs);
  EXPECT_EQ(t["lookaheads_used"], 2);
  EXPECT_EQ(t["lookaheads_replaced"], 1);
  EXPECT_EQ(t["lookaheads_discarded"], 1);
  EXPECT_EQ(t["solved_while_waiting"], 1);
  // neglect (20 + 2 + 25 + 3) plus interaction (3 + 3), over interaction.
  EXPECT_NEAR(t["fan_out"].get<double>(), 56.0 / 6.0, 1e-9);
  // q1 (2 s), q2 (3 s) and q3 (1 s) of one operator over 12 s; one success in 12 operator-s.
  EXPECT_NEAR(t["wall_s"].get<double>(), 12.0, kMs);
  EXPECT_EQ(t["operators"], 1);
  EXPECT_NEAR(t["utilisation"].get<double>(), 0.5, 1e-4);
  EXPECT_NEAR(t["successes_per_operator_hour"].get<double>(), 300.0, 0.1);
  // One success in the 6 s the operator was busy on them.
  EXPECT_NEAR(t["successes_per_busy_hour"].get<double>(), 600.0, 0.1);
  const std::string text = ReportText(Build());
  EXPECT_THAT(text, HasSubstr("paper idle s"));
  EXPECT_THAT(text, HasSubstr("successes/op-hour"));
  EXPECT_THAT(text, HasSubstr("successes/busy op-hour"));
  // Nothing was acted on yet: all 6 s went on unused answers.
  EXPECT_NEAR(t["operator_busy_s"].get<double>(), 3.0, kMs);
  EXPECT_NEAR(t["operator_on_unused_answers_s"].get<double>(), 3.0, kMs);
  EXPECT_NEAR(t["operator_on_unanswered_s"].get<double>(), 0.0, kMs);
  // The robots acted on q1 and q2; q3's answer (1 s) was dropped. A claim given back on q1
  // (0.3 s) is part of a used answer's cost; one on q4 (1 s), withdrawn unanswered, is not.
  Exec("UPDATE guidance_requests SET outcome = 'succeeded' WHERE request_id IN ('q1', 'q2')", {});
  for (const auto& [request, from, to] :
       {std::tuple{"q1", 1.5, 1.8}, std::tuple{"q4", 10.0, 11.0}}) {
    Exec(
        "INSERT INTO unanswered_claims (request_id, operator_id, claimed_ns, released_ns, why) "
        "VALUES (?, 'op', ?, ?, 'given_back')",
        {std::string(request), At(from), At(to)});
  }
  const nlohmann::ordered_json after = ReportJson(Build());
  const auto& split = after["time"][0];
  EXPECT_NEAR(split["operator_busy_s"].get<double>(), 7.3 / 2, kMs);
  EXPECT_NEAR(split["operator_on_unused_answers_s"].get<double>(), 1.0 / 2, kMs);
  EXPECT_NEAR(split["operator_on_unanswered_s"].get<double>(), 1.0 / 2, kMs);
  EXPECT_THAT(ReportText(Build()), HasSubstr("on unused answers s"));
}

TEST_F(ReportTest, PerConditionSuccessTimesAndFailures) {
  const nlohmann::ordered_json j = ReportJson(Build());
  ASSERT_EQ(j["conditions"].size(), 2u);
  const auto& p = j["conditions"][0];
  EXPECT_EQ(p["condition"], "parallel");
  EXPECT_EQ(p["guidance"], "operator:synthetic");
  EXPECT_EQ(p["success"]["runs"], 2);
  EXPECT_EQ(p["success"]["successes"], 1);
  EXPECT_NEAR(p["success"]["ci95"][0].get<double>(), 0.0945, 1e-4);  // Wilson 1/2
  EXPECT_NEAR(p["success"]["ci95"][1].get<double>(), 0.9055, 1e-4);
  EXPECT_NEAR(p["guidance_s"]["mean"].get<double>(), 15.0, kMs);
  EXPECT_NEAR(p["guidance_s"]["sd"].get<double>(), 7.0711, 1e-4);
  EXPECT_NEAR(p["guidance_s"]["ci95"][0].get<double>(), 15.0 - 12.706 * 5.0, 1e-2);
  EXPECT_NEAR(p["planning_s"]["mean"].get<double>(), 35.0, kMs);
  EXPECT_NEAR(p["idle_s"]["mean"].get<double>(), 18.5, kMs);
  EXPECT_EQ(p["failures"]["planning"], 1);
  EXPECT_EQ(p["interrupted"], 0);
  const auto& i = j["conditions"][1];
  EXPECT_EQ(i["condition"], "individual");
  EXPECT_EQ(i["failures"]["time_limit"], 1);
  EXPECT_EQ(i["interrupted"], 1);
  EXPECT_NEAR(i["planning_s"]["mean"].get<double>(), 55.0, kMs);
}

TEST_F(ReportTest, GuidanceAndScenes) {
  const nlohmann::ordered_json j = ReportJson(Build());
  ASSERT_EQ(j["guidance"].size(), 1u);
  EXPECT_EQ(j["guidance"][0]["source"], "operator:synthetic");
  EXPECT_EQ(j["guidance"][0]["runs"], 4);
  EXPECT_NEAR(j["guidance"][0]["actions_proposed"]["mean"].get<double>(), 3.5, kMs);
  EXPECT_NEAR(j["guidance"][0]["actions_successful"]["mean"].get<double>(), 1.25, kMs);
  ASSERT_EQ(j["scenes"].size(), 4u);
  EXPECT_EQ(j["scenes"][0]["scene"], "s1");
  EXPECT_EQ(j["scenes"][0]["condition"], "individual");
  EXPECT_NEAR(j["scenes"][0]["planning_s"]["mean"].get<double>(), 50.0, kMs);
  EXPECT_TRUE(j["scenes"][0]["planning_s"]["ci95"][0].is_null());  // one run: unknown
}

TEST_F(ReportTest, PerRobotWaitsAndSharesToTheMillisecond) {
  const nlohmann::ordered_json j = ReportJson(Build());
  ASSERT_EQ(j["robots"].size(), 2u);
  const auto& r1 = j["robots"][0];
  EXPECT_EQ(r1["robot_id"], "r1");
  EXPECT_EQ(r1["runs"], 3);
  EXPECT_NEAR(r1["idle_s"].get<double>(), 36.0, kMs);
  EXPECT_EQ(r1["requests"], 2);
  EXPECT_NEAR(r1["mean_wait_s"].get<double>(), 2.0005, kMs);
  EXPECT_NEAR(r1["longest_wait_s"].get<double>(), 3.001, kMs);
  EXPECT_NEAR(r1["observed_s"].get<double>(), 10.0, kMs);
  EXPECT_NEAR(r1["shares"]["planning"].get<double>(), 0.4999, 1e-4);
  EXPECT_NEAR(r1["shares"]["waiting"].get<double>(), 0.4001, 1e-4);
  EXPECT_NEAR(r1["shares"]["executing"].get<double>(), 0.1, 1e-4);
  EXPECT_NEAR(r1["shares"]["no_work"].get<double>(), 0.0, 1e-4);
  const auto& r2 = j["robots"][1];
  EXPECT_NEAR(r2["mean_wait_s"].get<double>(), 3.25, kMs);  // 4.5 answered, 2.0 withdrawn
  EXPECT_NEAR(r2["longest_wait_s"].get<double>(), 4.5, kMs);
  EXPECT_NEAR(r2["shares"]["waiting"].get<double>(), 6.5 / 12.0, 1e-4);
  EXPECT_EQ(j["waits_s"].size(), 4u);
  EXPECT_NEAR(j["waits_s"][0].get<double>(), 3.001, kMs);
}

TEST_F(ReportTest, OperatorUtilisationResponseAndSwitches) {
  const nlohmann::ordered_json j = ReportJson(Build());
  ASSERT_EQ(j["operators"].size(), 1u);
  const auto& o = j["operators"][0];
  EXPECT_EQ(o["operator_id"], "op");
  EXPECT_EQ(o["answered"], 3);
  EXPECT_NEAR(o["busy_s"].get<double>(), 6.0, kMs);  // 2 + 3 + 1
  EXPECT_NEAR(o["wall_s"].get<double>(), 100.0, kMs);
  EXPECT_NEAR(o["utilisation"].get<double>(), 0.06, 1e-5);
  EXPECT_NEAR(o["mean_response_s"].get<double>(), 8.5 / 3.0, kMs);  // 3, 4.5, 1
  EXPECT_EQ(o["switches"], 2);                                      // r1, r2, r1
  EXPECT_NEAR(o["time_per_answer_s"].get<double>(), 2.0, kMs);
  EXPECT_EQ(o["unanswered_claims"], 0);
}

// A claim given back (or put off, or lapsed) was the operator's time too: it is busy time.
TEST_F(ReportTest, ClaimsThatEndedUnansweredCountAsTheOperatorsTime) {
  // op held q4 (r2's, withdrawn at 12 s) from 10.5 s to 11.5 s, then let it go.
  Exec(
      "INSERT INTO unanswered_claims (request_id, operator_id, claimed_ns, released_ns, why) "
      "VALUES ('q4', 'op', ?, ?, 'given_back')",
      {At(10.5), At(11.5)});
  const nlohmann::ordered_json j = ReportJson(Build());
  ASSERT_EQ(j["operators"].size(), 1u);
  const auto& o = j["operators"][0];
  EXPECT_EQ(o["answered"], 3);
  EXPECT_EQ(o["unanswered_claims"], 1);
  EXPECT_NEAR(o["unanswered_s"].get<double>(), 1.0, kMs);
  EXPECT_NEAR(o["busy_s"].get<double>(), 7.0, kMs);  // 2 + 3 + 1, and the 1 s held
  EXPECT_NEAR(o["utilisation"].get<double>(), 0.07, 1e-5);
  EXPECT_NEAR(o["time_per_answer_s"].get<double>(), 7.0 / 3.0, kMs);
  EXPECT_THAT(ReportText(Build()), HasSubstr("unanswered claims"));
  // The timeline of r2's group shows that second of the operator's focus on r2.
  bool drawn = false;
  for (const Timeline& t : Build().timelines) {
    for (const Segment& s : t.segments) {
      drawn = drawn || (s.lane == "operator" && s.kind == "r2" &&
                        std::abs(s.start_s - 10.5) < kMs && std::abs(s.end_s - 11.5) < kMs);
    }
  }
  EXPECT_TRUE(drawn);
}

TEST_F(ReportTest, TimelinesPerGroupWithTheOperatorsFocus) {
  const nlohmann::ordered_json j = ReportJson(Build());
  ASSERT_EQ(j["timelines"].size(), 1u);  // the other groups recorded no states
  const auto& t = j["timelines"][0];
  EXPECT_THAT(t["title"].get<std::string>(), HasSubstr("parallel / repetition 0 / group 0"));
  EXPECT_NEAR(t["length_s"].get<double>(), 12.0, kMs);
  EXPECT_EQ(t["lanes"], nlohmann::ordered_json::parse(R"(["r1", "r2"])"));
  int operator_segments = 0;
  for (const auto& s : t["segments"]) {
    if (s["lane"] != "operator") continue;
    ++operator_segments;
    if (s["kind"] == "r2") {
      EXPECT_NEAR(s["start_s"].get<double>(), 4.5, kMs);
      EXPECT_NEAR(s["end_s"].get<double>(), 7.5, kMs);
    }
  }
  EXPECT_EQ(operator_segments, 3);
  ReportQuery none;
  none.max_timelines = 0;
  const Report r = Build(none);
  EXPECT_TRUE(r.timelines.empty());
  EXPECT_EQ(r.timelines_left_out, 1);
}

TEST_F(ReportTest, CompareGivesDifferencesWithIntervals) {
  ReportQuery q;
  q.compare_a = "parallel";
  q.compare_b = "individual";
  const nlohmann::ordered_json j = ReportJson(Build(q));
  const auto& overall = j["comparison"]["overall"];
  ASSERT_EQ(overall[0]["metric"], "success_rate");
  EXPECT_NEAR(overall[0]["difference"].get<double>(), 0.0, 1e-9);
  ASSERT_EQ(overall[2]["metric"], "planning_s");
  EXPECT_NEAR(overall[2]["difference"].get<double>(), -20.0, kMs);
  // Welch: se = sqrt(50 / 2 + 50 / 2) = 7.071, df = 2, t = 4.303.
  EXPECT_NEAR(overall[2]["ci95"][0].get<double>(), -20.0 - 4.303 * 7.0711, 1e-2);
  EXPECT_NEAR(overall[2]["ci95"][1].get<double>(), -20.0 + 4.303 * 7.0711, 1e-2);
  ASSERT_EQ(j["comparison"]["scenes"].size(), 2u);
  EXPECT_TRUE(j["comparison"]["scenes"][0]["planning_s"]["ci95"][0].is_null());
  EXPECT_EQ(overall.size(), 6u);  // no record here splits its time: no idle rows
}

// Where both sides' records split their time, the comparison has the paper's idle time and the
// idle time with nothing to compute.
TEST_F(ReportTest, CompareGivesThePapersIdleTimeWhereTheRecordsSplitTheTime) {
  const auto split = [this](const char* job, double paper_idle_s, double idle_s) {
    Exec("UPDATE job_results SET result_json = ? WHERE job_id = ?",
         {nlohmann::json{{"time_split",
                          {{"planning_s", 20},
                           {"executing_s", 2},
                           {"waiting_s", 6},
                           {"speculating_s", 0},
                           {"idle_s", idle_s},
                           {"paper_idle_s", paper_idle_s},
                           {"operator_s", 3}}}}
              .dump(),
          std::string(job)});
  };
  split("j1", 3, 1);
  split("j2", 5, 2);
  split("j3", 0, 0);
  split("j4", 0, 1);
  ReportQuery q;
  q.compare_a = "parallel";
  q.compare_b = "individual";
  const nlohmann::ordered_json j = ReportJson(Build(q));
  const auto& overall = j["comparison"]["overall"];
  ASSERT_EQ(overall.size(), 9u);
  EXPECT_EQ(overall[6]["metric"], "paper_idle_s");
  EXPECT_NEAR(overall[6]["a"].get<double>(), 4.0, kMs);
  EXPECT_NEAR(overall[6]["b"].get<double>(), 0.0, kMs);
  EXPECT_NEAR(overall[6]["difference"].get<double>(), 4.0, kMs);
  EXPECT_EQ(overall[7]["metric"], "no_work_s");
  EXPECT_NEAR(overall[7]["difference"].get<double>(), 1.0, kMs);
  EXPECT_EQ(overall[8]["metric"], "speculating_s");
}

TEST_F(ReportTest, FiltersAndReadableRefusals) {
  ReportQuery q;
  q.condition = "individual";
  const Report r = Build(q);
  ASSERT_EQ(r.conditions.size(), 1u);
  EXPECT_EQ(r.robots.size(), 1u);  // only r1 ran individual jobs
  q.condition = "nope";
  EXPECT_THAT(BuildReport(*db_, q).message(), HasSubstr("no condition named 'nope'"));
  ReportQuery e;
  e.experiment = "other";
  EXPECT_THAT(BuildReport(*db_, e).message(),
              HasSubstr("no experiment named 'other'; the database has: exp"));
  ReportQuery c;
  c.compare_a = "parallel";
  c.compare_b = "missing";
  EXPECT_THAT(BuildReport(*db_, c).message(), HasSubstr("'missing' has no finished runs"));
}

TEST_F(ReportTest, TextCsvAndHtmlCarryTheSameFigures) {
  ReportQuery q;
  q.compare_a = "parallel";
  q.compare_b = "individual";
  const Report r = Build(q);
  const std::string text = ReportText(r);
  EXPECT_THAT(text, HasSubstr("Per condition (the paper's Table II)"));
  EXPECT_THAT(text, HasSubstr("50% [9%, 91%]"));
  EXPECT_THAT(text, HasSubstr("15.0 (7.1)"));
  const std::string csv = ReportCsv(r);
  EXPECT_THAT(csv, HasSubstr("# conditions\n"));
  EXPECT_THAT(csv, HasSubstr("success_rate,success_ci_low,success_ci_high"));
  EXPECT_THAT(csv, HasSubstr("0.5000,0.0945,0.9055"));
  ASSERT_TRUE(WriteCsvFiles(r, dir_ / "csv").ok());
  for (const char* name : {"conditions", "guidance", "scenes", "robots", "operators", "comparison"})
    EXPECT_TRUE(fs::exists(dir_ / "csv" / (std::string(name) + ".csv"))) << name;
  const std::string html = ReportHtml(r);
  EXPECT_THAT(html, HasSubstr("<svg"));
  EXPECT_THAT(html, HasSubstr("Success rate per scene"));
  EXPECT_THAT(html, ::testing::Not(HasSubstr("src=")));  // self-contained
  EXPECT_THAT(html, ::testing::Not(HasSubstr("href=")));
  EXPECT_THAT(ReportHtml(r, true), HasSubstr("http-equiv=\"refresh\""));
}

TEST_F(ReportTest, PaperTablesSetOursBesideThePapersMatchedByWhatEachConditionRan) {
  // A baseline beside the fixture's operator conditions: RRT without guidance, one robot.
  Exec(
      "INSERT INTO conditions (id, experiment_id, name, robots, guidance, planner, time_limit_s, "
      "push_time_limit_s, budget_clock, operator_kind, policy) "
      "VALUES (3, 1, 'plain', 1, 'none', 'rrt', 300, 10, 'wall', '', 'fifo')",
      {});
  for (const auto& [id, scene] : {std::pair{"j6", "s1"}, std::pair{"j7", "s2"}}) {
    Exec(
        "INSERT INTO jobs (id, experiment_id, condition_id, group_index, repetition, scene_name, "
        "scene_json, seed, status, robot_id, attempts) "
        "VALUES (?, 1, 3, 0, 0, ?, '{}', 1, 'done', 'r1', 1)",
        {std::string(id), std::string(scene)});
  }
  Result("j6", "r1", 0, "planning", 100, 0, 0, 0, 0);
  Result("j7", "r1", 1, "", 20, 0, 0, 0, 0);
  const std::vector<Table> tables = PaperTables(Build());
  ASSERT_EQ(tables.size(), 5u);
  const std::string text = TablesText(tables);

  // Fig. 6: the paper's rows with their Wilson intervals, ours under the method each ran.
  EXPECT_THAT(text, HasSubstr("paper: GRTC-HITL"));
  EXPECT_THAT(text, HasSubstr("72% [63%, 80%]"));
  EXPECT_THAT(text, HasSubstr("ours: exp/individual, the synthetic operator"));
  EXPECT_THAT(text, HasSubstr("ours: exp/plain"));
  // Two robots at once is neither one robot a run nor the paper's four.
  EXPECT_THAT(text, ::testing::Not(HasSubstr("exp/parallel")));
  const Table& fig6 = tables[0];
  ASSERT_GE(fig6.rows.size(), 2u);
  EXPECT_EQ(fig6.rows[1][0], "ours: exp/individual, the synthetic operator");
  EXPECT_EQ(fig6.rows[1][2], "50% [9%, 91%]");  // j3 succeeded, j4 did not
  EXPECT_EQ(fig6.rows[0][3], "-");              // the paper gives no overall planning time
  // RRT's row sits under the paper's RRT (the fourth method): after its "paper: RRT" row.
  size_t rrt = 0;
  for (size_t i = 0; i < fig6.rows.size(); ++i) {
    if (fig6.rows[i][0] == "paper: RRT") rrt = i;
  }
  ASSERT_LT(rrt + 1, fig6.rows.size());
  EXPECT_EQ(fig6.rows[rrt + 1][0], "ours: exp/plain");
  EXPECT_EQ(fig6.rows[rrt + 1][2], "50% [9%, 91%]");

  // Per scene: guided 50 s against RRT's 100 s on s1 (lower), 60 s against 20 s on s2.
  const Table& scenes = tables[1];
  ASSERT_EQ(scenes.rows.size(), 3u);
  EXPECT_THAT(scenes.rows[0], ::testing::ElementsAre("s1", "50.0", "RRT", "100.0", "yes"));
  EXPECT_THAT(scenes.rows[1], ::testing::ElementsAre("s2", "60.0", "RRT", "20.0", "no"));
  EXPECT_EQ(scenes.rows[2].back(), "in 1 of 2 scenes");

  // Table I: proposed actions 2 and 4 (3.0, sd 1.4) beside the paper's 4.9 (3.3).
  EXPECT_THAT(text, HasSubstr("4.9 (3.3)"));
  EXPECT_THAT(tables[2].rows[1], ::testing::Contains("3.0 (1.4)"));
  // Table II: the individual condition beside the paper's; no run of ours at four robots.
  const Table& table2 = tables[3];
  ASSERT_EQ(table2.rows.size(), 3u);
  EXPECT_EQ(table2.rows[0][0], "paper: parallel");
  EXPECT_EQ(table2.rows[1][0], "paper: individual");
  EXPECT_EQ(table2.rows[2][0], "ours: exp/individual, the synthetic operator");
  EXPECT_EQ(table2.rows[0][5], "14.8 (9.4)");
  EXPECT_EQ(table2.rows[2][5], "-");  // the fixture's records do not split their time

  const std::string csv = TablesCsv(tables);
  EXPECT_THAT(csv, HasSubstr("# paper_fig6\nmethod,runs,success_rate,success_ci_low"));
  EXPECT_THAT(csv, HasSubstr("# paper_table2\n"));
}

}  // namespace
}  // namespace gf::reports

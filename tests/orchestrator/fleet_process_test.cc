// The fleet as it runs: `guidefleet run` with its worker processes over DDS on loopback, recording
// to a real SQLite file; workers and the orchestrator killed with SIGKILL.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <analytics/database.h>
#include <reports/report.h>

#include "../support/dds_domain.h"
#include "../support/processes.h"
#include "../support/scratch_dir.h"

namespace gf {
namespace {

namespace fs = std::filesystem;
using analytics::AsDouble;
using analytics::AsInt;
using analytics::AsText;
using Clock = std::chrono::steady_clock;

class FleetProcessTest : public ::testing::Test {
 protected:
  void TearDown() override {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }

  // Starts `guidefleet run quick.toml` with extra arguments.
  pid_t StartRun(const std::vector<std::string>& extra) {
    std::vector<std::string> args = {
        "run", std::string(GUIDEFLEET_SOURCE_DIR) + "/experiments/quick.toml"};
    args.insert(args.end(), extra.begin(), extra.end());
    return Start(args);
  }

  // Starts guidefleet with `arguments` on this test's database (and DDS domain, and a free terminal
  // port); output is appended
  // to files in the test directory.
  pid_t Start(const std::vector<std::string>& arguments) {
    std::vector<std::string> args = arguments;
    args.insert(args.end(), {"--db", db_});
    if (arguments.front() != "submit")
      args.insert(args.end(), {"--domain", std::to_string(domain_)});
    // The operator terminal on a free port: tests run side by side.
    if (arguments.front() == "run" || arguments.front() == "serve")
      args.insert(args.end(), {"--port", "0"});
    const pid_t pid = testing::Spawn(GUIDEFLEET_BINARY, args, (dir_ / "stdout").string(),
                                     (dir_ / "stderr").string());
    EXPECT_GT(pid, 0);
    return pid;
  }

  // Waits for the process to exit (bounded); its exit code, or -1.
  int Wait(pid_t pid, double timeout_s) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
    int status = 0;
    while (Clock::now() < deadline) {
      if (waitpid(pid, &status, WNOHANG) == pid) {
        if (pid == pid_) pid_ = 0;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return -1;
  }

  // Polls the database until `condition` holds (bounded).
  bool WaitFor(const std::function<bool(analytics::Database&)>& condition, double timeout_s) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (Clock::now() < deadline) {
      if (fs::exists(db_)) {
        auto db = analytics::Database::Open(db_);
        if (db.ok() && condition(**db)) return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    return false;
  }

  int64_t Count(analytics::Database& db, const std::string& sql) {
    auto rows = db.Query(sql);
    return rows.ok() && !rows->empty() ? AsInt((*rows)[0][0]) : -1;
  }

  const gf::testing::ScratchDir dir_{"gf_fleet"};
  const std::string db_ = (dir_ / "fleet.db").string();
  const int domain_ = static_cast<int>(gf::testing::ExclusiveDomain());
  pid_t pid_ = 0;
};

TEST_F(FleetProcessTest, QuickExperimentRecordsEveryJobAndEveryRequestsLifecycle) {
  pid_ = StartRun({"--robots", "2", "--seed", "7"});
  ASSERT_EQ(Wait(pid_, 400.0), 0) << "see " << (dir_ / "stderr");
  auto db = analytics::Database::Open(db_);
  ASSERT_TRUE(db.ok());
  analytics::Database& d = **db;
  EXPECT_EQ(d.IntegrityCheck(), "ok");
  EXPECT_EQ(Count(d, "SELECT COUNT(*) FROM jobs WHERE status = 'done'"), 4);
  // --seed 7 instead of the file's 1: job k ran with 7 + k, and the experiment says so.
  EXPECT_EQ(Count(d, "SELECT seed FROM experiments"), 7);
  EXPECT_EQ(Count(d, "SELECT MIN(seed) FROM jobs"), 7);
  EXPECT_EQ(Count(d, "SELECT MAX(seed) FROM jobs"), 10);
  EXPECT_EQ(Count(d,
                  "SELECT COUNT(*) FROM job_results r JOIN jobs j ON j.id = r.job_id WHERE "
                  "json_extract(r.result_json, '$.seed') = j.seed"),
            4);
  EXPECT_EQ(Count(d, "SELECT COUNT(*) FROM job_results"), 4);
  EXPECT_GT(Count(d, "SELECT COUNT(*) FROM guidance_requests"), 0);
  // Every request was either answered all the way through or withdrawn with a reason.
  EXPECT_EQ(Count(d,
                  "SELECT COUNT(*) FROM guidance_requests WHERE withdrawn_ns IS NULL AND (shown_ns "
                  "IS NULL OR "
                  "claimed_ns IS NULL OR answered_ns IS NULL OR delivered_ns IS NULL OR "
                  "resolved_ns IS NULL)"),
            0);
  EXPECT_EQ(Count(d,
                  "SELECT COUNT(*) FROM guidance_requests WHERE NOT (created_ns <= claimed_ns AND "
                  "claimed_ns <= answered_ns AND answered_ns <= delivered_ns AND delivered_ns <= "
                  "resolved_ns) AND "
                  "withdrawn_ns IS NULL"),
            0);
  // Each job's idle time (measured by its robot) is the sum of its requests' waits (as recorded).
  auto rows = d.Query(
      "SELECT r.job_id, r.idle_time_s, (SELECT SUM(delivered_ns - created_ns) FROM "
      "guidance_requests g WHERE g.job_id = "
      "r.job_id AND g.delivered_ns IS NOT NULL), (SELECT COUNT(*) FROM guidance_requests g WHERE "
      "g.job_id = r.job_id) "
      "FROM job_results r");
  ASSERT_TRUE(rows.ok());
  for (const auto& row : *rows) {
    const double idle = AsDouble(row[1]);
    const double waits = AsDouble(row[2]) * 1e-9;
    // The two differ by the DDS delivery of each answer: milliseconds, more on a loaded machine.
    EXPECT_NEAR(idle, waits, 0.25 * static_cast<double>(AsInt(row[3])) + 0.05) << AsText(row[0]);
  }
  EXPECT_GT(Count(d, "SELECT COUNT(*) FROM robot_states WHERE state = 'waiting'"), 0);
  EXPECT_GT(Count(d, "SELECT COUNT(*) FROM planning_calls"), 0);
  EXPECT_GT(Count(d, "SELECT COUNT(*) FROM actions"), 0);

  // The report over this real run agrees with the raw tables.
  reports::ReportQuery query;
  query.compare_a = "parallel";
  query.compare_b = "individual";
  auto report = reports::BuildReport(d, query);
  ASSERT_TRUE(report.ok()) << report.message();
  ASSERT_EQ(report->conditions.size(), 2u);
  for (const auto& c : report->conditions) EXPECT_EQ(c.success.trials, 2) << c.condition;
  ASSERT_EQ(report->operators.size(), 1u);
  EXPECT_EQ(report->operators[0].operator_id, "synthetic");
  EXPECT_EQ(report->operators[0].answered,
            Count(d, "SELECT COUNT(*) FROM guidance_requests WHERE answered_ns IS NOT NULL"));
  EXPECT_GT(report->operators[0].utilisation, 0.0);
  EXPECT_LE(report->operators[0].utilisation, 1.0);
  for (const auto& r : report->robots) {
    auto idle =
        d.Query("SELECT SUM(idle_time_s) FROM job_results WHERE robot_id = ?", {r.robot_id});
    EXPECT_NEAR(r.idle_s, AsDouble((*idle)[0][0]), 1e-6) << r.robot_id;
    EXPECT_NEAR(r.planning_share + r.executing_share + r.waiting_share + r.speculating_share +
                    r.no_work_share,
                1.0, 1e-9);
  }
  // The paper's planner idle time: 0 for a robot whose operator serves only it (what is left is
  // the delivery of each request and answer), more when two robots share the operator.
  ASSERT_EQ(report->time.size(), 2u);
  for (const auto& t : report->time) {
    EXPECT_EQ(t.runs, 2) << t.condition;
    EXPECT_LE(t.paper_idle_s.mean, t.waiting_s.mean + 1e-9) << t.condition;
    if (t.condition == "individual") {
      EXPECT_LT(t.paper_idle_s.mean, 0.5);
    }
    EXPECT_GT(t.operator_s.mean, 0.0) << t.condition;
    EXPECT_GT(t.busy_s, 0.0) << t.condition;
    EXPECT_LE(t.unused_answers_s + t.unanswered_s, t.busy_s + 1e-9) << t.condition;
  }
  EXPECT_FALSE(report->timelines.empty());
  ASSERT_TRUE(report->comparison.has_value());
}

TEST_F(FleetProcessTest, AKilledWorkerIsNoticedItsRequestsWithdrawnAndItsJobRunElsewhere) {
  pid_ = StartRun({"--robots", "2"});
  // The individual condition runs one job at a time, so one worker is busy and the other idle.
  int64_t victim = 0;
  std::string robot;
  ASSERT_TRUE(WaitFor(
      [&](analytics::Database& d) {
        auto rows = d.Query(
            "SELECT w.pid, w.robot_id FROM jobs j JOIN workers w ON w.robot_id = j.robot_id "
            "WHERE j.status = 'running' AND w.lost_ns IS NULL LIMIT 1");
        if (!rows.ok() || rows->empty()) return false;
        victim = AsInt((*rows)[0][0]);
        robot = AsText((*rows)[0][1]);
        return true;
      },
      60.0));
  const int64_t killed_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                std::chrono::system_clock::now().time_since_epoch())
                                .count();
  ASSERT_EQ(kill(static_cast<pid_t>(victim), SIGKILL), 0);
  ASSERT_EQ(Wait(pid_, 400.0), 0) << "see " << (dir_ / "stderr");
  auto db = analytics::Database::Open(db_);
  analytics::Database& d = **db;
  EXPECT_EQ(d.IntegrityCheck(), "ok");
  auto lost =
      d.Query("SELECT lost_ns FROM workers WHERE robot_id = ? AND pid = ?", {robot, victim});
  ASSERT_TRUE(lost.ok());
  ASSERT_EQ(lost->size(), 1u);
  const double noticed_s = static_cast<double>(AsInt((*lost)[0][0]) - killed_ns) * 1e-9;
  EXPECT_LT(noticed_s, 2.0);
  EXPECT_EQ(Count(d, "SELECT COUNT(*) FROM job_interruptions WHERE reason LIKE 'worker % lost'"),
            1);
  EXPECT_EQ(Count(d, "SELECT COUNT(*) FROM jobs WHERE status = 'done'"),
            4);  // rerun on the other worker
  EXPECT_EQ(Count(d, "SELECT COUNT(*) FROM events WHERE kind = 'worker_lost'"), 1);
  EXPECT_EQ(Count(d,
                  "SELECT COUNT(*) FROM guidance_requests WHERE withdrawn_ns IS NULL AND "
                  "answered_ns IS NULL"),
            0);
  std::printf("killed worker noticed after %.3f s\n", noticed_s);
}

TEST_F(FleetProcessTest, ResumingAfterTheOrchestratorIsKilledRepeatsNoCompletedJob) {
  pid_ = StartRun({"--robots", "2"});
  ASSERT_TRUE(WaitFor(
      [&](analytics::Database& d) {
        return Count(d, "SELECT COUNT(*) FROM jobs WHERE status = 'done'") >= 1;
      },
      200.0));
  ASSERT_EQ(kill(pid_, SIGKILL), 0);
  waitpid(pid_, nullptr, 0);
  pid_ = 0;
  std::vector<std::string> done_before;
  {
    auto db = analytics::Database::Open(db_);
    EXPECT_EQ((*db)->IntegrityCheck(), "ok");
    auto rows = (*db)->Query("SELECT id FROM jobs WHERE status = 'done'");
    for (const auto& row : *rows) done_before.push_back(AsText(row[0]));
  }
  ASSERT_FALSE(done_before.empty());
  pid_ = StartRun({"--robots", "2", "--resume"});
  ASSERT_EQ(Wait(pid_, 400.0), 0) << "see " << (dir_ / "stderr");
  auto db = analytics::Database::Open(db_);
  analytics::Database& d = **db;
  EXPECT_EQ(d.IntegrityCheck(), "ok");
  EXPECT_EQ(Count(d, "SELECT COUNT(*) FROM experiments"), 1);
  EXPECT_EQ(Count(d, "SELECT COUNT(*) FROM jobs WHERE status = 'done'"), 4);
  for (const std::string& id : done_before) {
    auto results = d.Query("SELECT COUNT(*) FROM job_results WHERE job_id = ?", {id});
    EXPECT_EQ(AsInt((*results)[0][0]), 1) << id << " ran again";
  }
  auto status = d.Query("SELECT status FROM experiments");
  EXPECT_EQ(AsText((*status)[0][0]), "finished");
}

// A scale model (`robot_cores`): two robots of 2 cores each on this machine. While it runs, each
// worker is in a cgroup of its own held to its share; the record is in model time (the run's
// recorded span times the time scale is the real time it took, less the start); every result says
// its time scale; the cgroups are gone when it ends.
TEST_F(FleetProcessTest, AScaleModelHoldsEachWorkerToItsShareAndRecordsModelTime) {
  const int cores = static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
  const double share = std::min(2.0, cores / 2.0);
  const double scale = 2.0 / share;
  const std::string scenes = std::string(GUIDEFLEET_SOURCE_DIR) + "/scenes/quick/";
  const fs::path file = dir_ / "scale.toml";
  std::ofstream(file) << "name = \"scale\"\nseed = 3\ntime_limit_s = 20\npush_time_limit_s = 5\n"
                         "budget_clock = \"wall\"\nrobot_cores = 2\n[operator]\nkind = "
                         "\"synthetic\"\n[[condition]]\nname = \"pair\"\nrobots = 2\n"
                         "guidance = \"operator\"\nscenes = [\""
                      << scenes << "quick-1.json\", \"" << scenes << "quick-2.json\"]\n";
  const auto started = Clock::now();
  pid_ = Start({"run", file.string()});
  const std::string name = "guidefleet-" + std::to_string(pid_);
  const fs::path v1 = fs::path("/sys/fs/cgroup/cpu") / name, v2 = fs::path("/sys/fs/cgroup") / name;
  // The quota of r2's cgroup, once set (its first number; "-1" or "max" before: unlimited).
  auto quota_us = [&]() -> long long {
    std::string text = testing::ReadFile((v1 / "r2" / "cpu.cfs_quota_us").string());
    if (text.empty()) text = testing::ReadFile((v2 / "r2" / "cpu.max").string());
    return text.empty() || !std::isdigit(static_cast<unsigned char>(text[0])) ? 0
                                                                              : std::stoll(text);
  };
  long long quota = 0;
  for (int i = 0; i < 300 && quota == 0; ++i) {
    const std::string said = testing::ReadFile((dir_ / "stderr").string());
    if (said.find("no cgroup cpu controller") != std::string::npos ||
        said.find("cannot make the cgroup") != std::string::npos)
      GTEST_SKIP() << said;
    quota = quota_us();
    if (quota == 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_EQ(quota, std::llround(share * 100'000));
  ASSERT_EQ(Wait(pid_, 400.0), 0) << "see " << (dir_ / "stderr");
  const double real_s = std::chrono::duration<double>(Clock::now() - started).count();
  EXPECT_FALSE(fs::exists(v1) || fs::exists(v2)) << "its cgroups were left behind";
  EXPECT_NE(
      testing::ReadFile((dir_ / "stderr").string()).find("scale model: 2 robots with 2 cores each"),
      std::string::npos);
  auto db = analytics::Database::Open(db_);
  ASSERT_TRUE(db.ok());
  analytics::Database& d = **db;
  EXPECT_EQ(Count(d, "SELECT COUNT(*) FROM jobs WHERE status = 'done'"), 2);
  auto span = d.Query("SELECT finished_ns - started_ns FROM experiments");
  ASSERT_TRUE(span.ok() && span->size() == 1u);
  const double model_s = static_cast<double>(AsInt((*span)[0][0])) * 1e-9;
  EXPECT_LE(model_s * scale, real_s + 0.5) << model_s << " s recorded, " << real_s << " s real";
  EXPECT_GE(model_s * scale, 0.6 * real_s) << model_s << " s recorded, " << real_s << " s real";
  const std::string scaled =
      scale > 1.0 ? "json_extract(result_json, '$.time_scale') = " + std::to_string(scale)
                  : "json_extract(result_json, '$.time_scale') IS NULL";
  EXPECT_EQ(Count(d, "SELECT COUNT(*) FROM job_results WHERE " + scaled), 2);
}

TEST_F(FleetProcessTest, ServeRunsSubmittedJobsAndStopsCleanlyOnCtrlC) {
  pid_ = Start({"serve", "--robots", "1"});
  // A job that plans for a long time: the paper's S1 without guidance, 300 s on the wall clock.
  const pid_t submit =
      Start({"submit", "builtin:paper-s1", "--guidance", "none", "--time-limit", "300"});
  ASSERT_EQ(Wait(submit, 30.0), 0);
  // Running, and the robot's planning state recorded: the job is assigned (and recorded running)
  // before its worker reports anything, so a stop right after the assignment may come before the
  // robot's first state.
  ASSERT_TRUE(WaitFor(
      [&](analytics::Database& d) {
        return Count(d, "SELECT COUNT(*) FROM jobs WHERE status = 'running'") == 1 &&
               Count(d, "SELECT COUNT(*) FROM robot_states WHERE robot_id = 'r1'") > 0;
      },
      60.0))
      << "serve said:\n"
      << testing::ReadFile((dir_ / "stderr").string());
  ASSERT_EQ(kill(pid_, SIGINT), 0);
  ASSERT_EQ(Wait(pid_, 30.0), 0) << "see " << (dir_ / "stderr");
  auto db = analytics::Database::Open(db_);
  analytics::Database& d = **db;
  EXPECT_EQ(d.IntegrityCheck(), "ok");
  EXPECT_EQ(Count(d, "SELECT COUNT(*) FROM jobs WHERE status = 'interrupted'"), 1);
  EXPECT_EQ(
      Count(d, "SELECT COUNT(*) FROM job_interruptions WHERE reason = 'the service was stopped'"),
      1);
  EXPECT_EQ(Count(d, "SELECT COUNT(*) FROM submissions WHERE status = 'taken'"), 1);
  auto status = d.Query("SELECT status FROM experiments");
  EXPECT_EQ(AsText((*status)[0][0]), "stopped");
  EXPECT_GT(Count(d, "SELECT COUNT(*) FROM robot_states WHERE robot_id = 'r1'"), 0);
}

}  // namespace
}  // namespace gf

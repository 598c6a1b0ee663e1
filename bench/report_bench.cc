// bench/report: how long do reports take on a database of 10,000 runs? Builds such a database
// (2 conditions x 10 scenes, groups of 4 robots, 5 requests and 12 robot states per run, seeded),
// then times the report in process and `guidefleet report` end to end, for every format.
// Target (issue 6): under 2 s. A benchmark: it prints, it asserts nothing.
// Usage: build/bench/report [RUNS] (default 10000).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include <analytics/database.h>
#include <reports/report.h>
#include <reports/report_html.h>
#include <reports/report_json.h>
#include <reports/report_text.h>

namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

void Must(const gf::core::Status& s) {
  if (!s.ok()) {
    std::fprintf(stderr, "%s\n", s.message().c_str());
    std::exit(1);
  }
}

void Fill(gf::analytics::Database& db, int runs) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int64_t t0 = 1'700'000'000'000'000'000;
  Must(db.Begin());
  Must(
      db.Execute("INSERT INTO experiments (id, name, config, seed, started_ns, finished_ns, "
                 "status) VALUES (1, 'bench', '', 1, ?, ?, 'finished')",
                 {t0, t0 + int64_t{runs} * 100'000'000'000 / 4}));
  for (int c = 1; c <= 2; ++c) {
    Must(
        db.Execute("INSERT INTO conditions (id, experiment_id, name, robots, guidance, planner, "
                   "time_limit_s, push_time_limit_s, budget_clock, operator_kind, policy) VALUES "
                   "(?, 1, ?, 4, 'operator', 'rrt', 300, 10, 'wall', 'synthetic', 'fifo')",
                   {int64_t{c}, std::string(c == 1 ? "parallel" : "individual")}));
  }
  for (int i = 0; i < runs; ++i) {
    const std::string job = "job-" + std::to_string(i);
    const std::string robot = "r" + std::to_string(i % 4 + 1);
    const int64_t start = t0 + int64_t{i / 4} * 100'000'000'000;
    const bool success = u(rng) < 0.7;
    Must(
        db.Execute("INSERT INTO jobs (id, experiment_id, condition_id, group_index, repetition, "
                   "scene_name, scene_json, seed, status, robot_id, attempts) VALUES (?, 1, ?, ?, "
                   "0, ?, '{}', ?, 'done', ?, 1)",
                   {job, int64_t{i % 2 + 1}, int64_t{i / 4}, "paper-s" + std::to_string(i % 10 + 1),
                    int64_t{i}, robot}));
    Must(db.Execute(
        "INSERT INTO job_results (job_id, attempt, robot_id, success, failure, "
        "planning_time_s, guidance_time_s, idle_time_s, actions_proposed, "
        "actions_succeeded, result_json, recorded_ns) VALUES (?, 1, ?, ?, ?, ?, ?, ?, "
        "?, ?, '{}', 0)",
        {job, robot, int64_t{success},
         success ? gf::analytics::Value(nullptr)
                 : gf::analytics::Value(std::string(u(rng) < 0.5 ? "planning" : "time_limit")),
         20 + 80 * u(rng), 10 + 20 * u(rng), 5 + 30 * u(rng), int64_t{5}, int64_t{3}}));
    int64_t t = start;
    for (int k = 0; k < 12; ++k) {
      const int64_t d = static_cast<int64_t>((1 + 5 * u(rng)) * 1e9);
      const char* state = k % 3 == 0 ? "waiting" : (k % 3 == 1 ? "planning" : "executing");
      Must(
          db.Execute("INSERT INTO robot_states (robot_id, job_id, state, start_ns, end_ns) "
                     "VALUES (?, ?, ?, ?, ?)",
                     {robot, job, std::string(state), t, t + d}));
      if (k % 3 == 0 && k / 3 < 5) {
        Must(db.Execute(
            "INSERT INTO guidance_requests (request_id, job_id, robot_id, created_ns, claimed_ns, "
            "answered_ns, delivered_ns, operator_id) VALUES (?, ?, ?, ?, ?, ?, ?, 'op')",
            {job + "/" + std::to_string(k), job, robot, t, t + d / 4, t + d, t + d}));
      }
      t += d;
    }
  }
  Must(db.Commit());
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 10000;
  const auto dir = std::filesystem::temp_directory_path() / "gf-report-bench";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto path = dir / "runs.db";
  {
    auto db = gf::analytics::Database::Open(path);
    if (!db.ok()) return 1;
    const auto t = Clock::now();
    Fill(**db, runs);
    std::printf("report benchmark: %d runs (%d requests, %d robot states); filled in %.1f s\n",
                runs, runs * 4, runs * 12, Since(t));
  }
  auto db = gf::analytics::Database::Open(path);
  gf::reports::ReportQuery query;
  query.compare_a = "parallel";
  query.compare_b = "individual";
  for (int round = 0; round < 3; ++round) {
    const auto t = Clock::now();
    auto report = gf::reports::BuildReport(**db, query);
    const double build = Since(t);
    if (!report.ok()) {
      std::fprintf(stderr, "%s\n", report.message().c_str());
      return 1;
    }
    const auto f = Clock::now();
    const size_t bytes = gf::reports::ReportText(*report).size() +
                         gf::reports::ReportJson(*report).dump().size() +
                         gf::reports::ReportHtml(*report).size();
    std::printf("round %d: report built in %.3f s, text+json+html written in %.3f s (%zu bytes)\n",
                round + 1, build, Since(f), bytes);
  }
  for (const char* format : {"text", "json", "html"}) {
    const std::string command = std::string(GUIDEFLEET_BINARY) + " report " + path.string() +
                                " --compare parallel,individual --format " + format +
                                " > /dev/null";
    const auto t = Clock::now();
    const int rc = std::system(command.c_str());
    std::printf("guidefleet report --format %s: %.3f s end to end (exit %d)\n", format, Since(t),
                rc);
  }
  std::filesystem::remove_all(dir);
  return 0;
}

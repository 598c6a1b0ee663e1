// Hosts whose clocks disagree (issue 14): two real worker processes over Cyclone DDS, one with its
// wall clock an hour ahead of the orchestrator's and one an hour behind (libfaketime shifts
// CLOCK_REALTIME in the worker's process only; its monotonic clock is left alone, as on a host
// whose NTP is off). Each runs an operator-guided job: every sample it sends is stamped and
// numbered on its own clock, and every sample it reads was numbered on the orchestrator's. The
// jobs must finish with their requests answered and the answers acted on, nothing refused on the
// wire, the requests and the record on the orchestrator's clock, and the offsets measured and
// recorded.
#include <chrono>
#include <filesystem>
#include <iostream>

#include <gtest/gtest.h>
#include <tests/support/process_fixture.h>

#include <analytics/database.h>

namespace gf {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFakeTime = "/usr/lib/x86_64-linux-gnu/faketime/libfaketime.so.1";

class ClockSkewTest : public testing::ProcessFixture {
 protected:
  // guidefleet ARGS, with the process's wall clock shifted by `shift` ("+1h", "-1h") if given.
  pid_t StartShifted(const std::string& name, const std::vector<std::string>& args,
                     const std::string& shift) {
    std::vector<std::string> env_args = {std::string("LD_PRELOAD=") + kFakeTime,
                                         "FAKETIME=" + shift, "FAKETIME_DONT_FAKE_MONOTONIC=1",
                                         "FAKETIME_NO_CACHE=1", GUIDEFLEET_BINARY};
    env_args.insert(env_args.end(), args.begin(), args.end());
    return StartProgram("/usr/bin/env", name, env_args);
  }
};

TEST_F(ClockSkewTest, WorkersAnHourAheadAndAnHourBehindRunTheirJobsOnTheOrchestratorsClock) {
  if (!fs::exists(kFakeTime)) GTEST_SKIP() << "libfaketime is not installed (apt install faketime)";
  const std::string db = Path("fleet.db");
  const auto wall_before = std::chrono::system_clock::now();
  StartShifted("ahead", {"worker", "--robot-id", "r1", "--domain", domain()}, "+1h");
  StartShifted("behind", {"worker", "--robot-id", "r2", "--domain", domain()}, "-1h");
  Start("serve", {"serve", "--robots", "2", "--workers", "external", "--operator", "synthetic",
                  "--db", db, "--domain", domain(), "--port", "0"});
  ASSERT_TRUE(WaitForOutput("serve", "operator terminal", 30.0)) << Output("serve.err");
  const std::string quick = std::string(GUIDEFLEET_SOURCE_DIR) + "/scenes/quick/";
  {
    // quick-2 twice: with the default hand the synthetic operator solves it in 3 actions, where
    // quick-1 often runs out of time whatever the clocks.
    ASSERT_EQ(Run("submit",
                  {"submit", "--db", db, quick + "quick-2.json", quick + "quick-2.json",
                   "--time-limit", "120"},
                  30.0),
              0)
        << Output("submit.err");
  }

  // Both jobs end (bounded).
  const std::vector<analytics::Row> results = QueryWhen(
      db,
      "SELECT robot_id, success, actions_proposed, failure, planning_time_s FROM job_results "
      "ORDER BY robot_id",
      2, 240.0);
  ASSERT_EQ(results.size(), 2u) << Output("serve.err") << Output("ahead.err")
                                << Output("behind.err");
  const auto wall_after = std::chrono::system_clock::now();
  auto db_handle = analytics::Database::Open(db);
  ASSERT_TRUE(db_handle.ok());
  analytics::Database& d = **db_handle;
  // Each robot took one job (whether it succeeds is the planner's business under a wall-clock
  // budget; here both usually do, in 3 actions).
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(analytics::AsText(results[i][0]), i == 0 ? "r1" : "r2");
    std::cout << analytics::AsText(results[i][0]) << ": success "
              << analytics::AsText(results[i][1]) << ", " << analytics::AsText(results[i][2])
              << " actions, " << analytics::AsDouble(results[i][4]) << " s\n";
  }

  // Every request was answered, and its times are the orchestrator's: within the test's window
  // on this host's clock, not an hour off.
  const int64_t lo =
      std::chrono::duration_cast<std::chrono::nanoseconds>(wall_before.time_since_epoch()).count();
  const int64_t hi =
      std::chrono::duration_cast<std::chrono::nanoseconds>(wall_after.time_since_epoch()).count();
  for (const char* robot : {"r1", "r2"}) {
    auto requests =
        d.Query(std::string("SELECT count(*), sum(answered_ns IS NOT NULL), min(created_ns), "
                            "max(created_ns), sum(resolved_ns IS NOT NULL) FROM "
                            "guidance_requests WHERE robot_id = '") +
                robot + "'");
    ASSERT_TRUE(requests.ok());
    const auto& row = (*requests)[0];
    EXPECT_GE(analytics::AsDouble(row[0]), 1.0) << robot << " asked nothing";
    EXPECT_EQ(analytics::AsText(row[0]), analytics::AsText(row[1])) << robot << ": unanswered";
    EXPECT_GE(static_cast<int64_t>(analytics::AsDouble(row[2])), lo) << robot;
    EXPECT_LE(static_cast<int64_t>(analytics::AsDouble(row[3])), hi) << robot;
    // The answers reached the robot: it reported what became of the actions.
    EXPECT_GE(analytics::AsDouble(row[4]), 1.0) << robot << ": no action's outcome reported";
  }
  // The offsets were measured and recorded.
  auto offsets = d.Query("SELECT robot_id, clock_offset_s FROM workers ORDER BY robot_id");
  ASSERT_TRUE(offsets.ok());
  ASSERT_EQ(offsets->size(), 2u);
  EXPECT_NEAR(analytics::AsDouble((*offsets)[0][1]), 3600.0, 5.0);
  EXPECT_NEAR(analytics::AsDouble((*offsets)[1][1]), -3600.0, 5.0);
  std::cout << "clock offsets measured: r1 " << analytics::AsDouble((*offsets)[0][1]) << " s, r2 "
            << analytics::AsDouble((*offsets)[1][1]) << " s\n";

  // Nothing was refused on the wire, in either direction, and serve warned about both clocks.
  StopAll();
  const std::string serve = Output("serve.err") + Output("serve.out");
  EXPECT_EQ(serve.find("the wire: refused samples"), std::string::npos) << serve;
  EXPECT_NE(serve.find("worker r1's clock is 3600"), std::string::npos) << serve;
  EXPECT_NE(serve.find("worker r2's clock is 3600"), std::string::npos) << serve;
  for (const char* worker : {"ahead", "behind"}) {
    const std::string log =
        Output(std::string(worker) + ".err") + Output(std::string(worker) + ".out");
    EXPECT_EQ(log.find("implausible"), std::string::npos) << worker << ":\n" << log;
    EXPECT_EQ(log.find("ignoring job"), std::string::npos) << worker << ":\n" << log;
  }
}

}  // namespace
}  // namespace gf

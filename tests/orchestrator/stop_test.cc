// Every wait of the product ends on a stop request: SIGTERM sent to `guidefleet` in each phase -
// waiting for workers (local and external), running jobs, waiting for a person's answer, and
// reporting - ends it cleanly within a few seconds, with the database intact and the interrupted
// jobs recorded as such.
#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <analytics/database.h>

#include "../support/dds_domain.h"
#include "../support/processes.h"
#include "../support/scratch_dir.h"

namespace gf {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

class StopTest : public ::testing::Test {
 protected:
  void TearDown() override {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }

  // Starts guidefleet with `args` on this test's database, DDS domain and a free terminal port.
  void Start(std::vector<std::string> args) {
    args.insert(args.end(), {"--db", db_});
    if (args.front() == "run" || args.front() == "serve") {
      args.insert(args.end(), {"--domain", std::to_string(domain_), "--port", "0"});
    }
    pid_ = testing::Spawn(GUIDEFLEET_BINARY, args, (dir_ / "stdout").string(),
                          (dir_ / "stderr").string());
    ASSERT_GT(pid_, 0);
  }

  std::string Err() const { return testing::ReadFile((dir_ / "stderr").string()); }

  // Polls until `condition` holds (bounded); false on timeout or when the process ended first.
  bool WaitFor(const std::function<bool()>& condition, double timeout_s) {
    return testing::WaitWhileRunning(pid_, condition, timeout_s);
  }

  bool Logged(const std::string& text) const { return Err().find(text) != std::string::npos; }

  // The number `sql` counts in the database (-1 when it cannot be read yet).
  int64_t Count(const std::string& sql) const {
    if (!fs::exists(db_)) return -1;
    auto db = analytics::Database::Open(db_);
    if (!db.ok()) return -1;
    auto rows = (*db)->Query(sql);
    return rows.ok() && !rows->empty() ? analytics::AsInt((*rows)[0][0]) : -1;
  }

  // Sends SIGTERM; the exit status within `bound_s` (-1: did not exit, or died by a signal) and
  // how long it took.
  std::pair<int, double> Terminate(double bound_s) {
    const auto start = Clock::now();
    kill(pid_, SIGTERM);
    const int code = testing::WaitExit(pid_, bound_s);
    if (code != -1) pid_ = 0;
    return {code, std::chrono::duration<double>(Clock::now() - start).count()};
  }

  std::string Quick() const {
    return std::string(GUIDEFLEET_SOURCE_DIR) + "/experiments/quick.toml";
  }

  const gf::testing::ScratchDir dir_{"gf_stop"};
  const std::string db_ = (dir_ / "fleet.db").string();
  const int domain_ = static_cast<int>(gf::testing::ExclusiveDomain());
  pid_t pid_ = 0;
};

TEST_F(StopTest, ServeWaitingForExternalWorkersStops) {
  Start({"serve", "--workers", "external", "--robots", "2"});
  ASSERT_TRUE(WaitFor([&] { return Logged("waiting for 2 workers"); }, 30.0)) << Err();
  const auto [code, took_s] = Terminate(5.0);
  EXPECT_EQ(code, 130) << Err();
  EXPECT_LT(took_s, 5.0);
  EXPECT_TRUE(Logged("stopped while waiting for workers")) << Err();
}

TEST_F(StopTest, RunWaitingForExternalWorkersStops) {
  Start({"run", Quick(), "--workers", "external"});
  ASSERT_TRUE(WaitFor([&] { return Logged("waiting for 2 workers"); }, 30.0)) << Err();
  const auto [code, took_s] = Terminate(5.0);
  EXPECT_EQ(code, 130) << Err();
  EXPECT_LT(took_s, 5.0);
}

TEST_F(StopTest, ARunningExperimentStopsAndItsRunningJobsAreInterrupted) {
  Start({"run", Quick(), "--robots", "2"});
  ASSERT_TRUE(WaitFor(
      [&] { return Count("SELECT COUNT(*) FROM jobs WHERE status = 'running'") > 0; }, 120.0))
      << Err();
  const auto [code, took_s] = Terminate(15.0);
  EXPECT_EQ(code, 130) << Err();
  EXPECT_LT(took_s, 15.0);
  auto db = analytics::Database::Open(db_);
  ASSERT_TRUE(db.ok());
  EXPECT_EQ((*db)->IntegrityCheck(), "ok");
  EXPECT_EQ(Count("SELECT COUNT(*) FROM jobs WHERE status = 'running'"), 0);
  EXPECT_GT(Count("SELECT COUNT(*) FROM job_interruptions WHERE reason LIKE '%stopped%'"), 0);
}

TEST_F(StopTest, ARunWaitingForAPersonsAnswerStops) {
  Start({"run", Quick(), "--operator", "human"});
  ASSERT_TRUE(WaitFor([&] { return Count("SELECT COUNT(*) FROM guidance_requests") > 0; }, 120.0))
      << Err();
  const auto [code, took_s] = Terminate(15.0);
  EXPECT_EQ(code, 130) << Err();
  EXPECT_LT(took_s, 15.0);
  EXPECT_EQ(Count("SELECT COUNT(*) FROM jobs WHERE status = 'running'"), 0);
}

TEST_F(StopTest, ReportingStops) {
  // A database with a finished experiment in it, then a report of it stopped as it starts.
  Start({"run", Quick(), "--robots", "2"});
  ASSERT_TRUE(WaitFor([&] { return Count("SELECT COUNT(*) FROM job_results") > 0; }, 200.0))
      << Err();
  Terminate(15.0);
  for (int i = 0; i < 5; ++i) {
    Start({"report", db_, "--format", "html", "--out", (dir_ / "report.html").string()});
    // Stopped at once (by the signal) or done already: either way within the bound.
    EXPECT_LT(Terminate(5.0).second, 5.0);
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
      pid_ = 0;
    }
  }
  auto db = analytics::Database::Open(db_);
  ASSERT_TRUE(db.ok());
  EXPECT_EQ((*db)->IntegrityCheck(), "ok");
}

}  // namespace
}  // namespace gf

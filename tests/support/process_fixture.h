// A test that runs guidefleet (and other programs) as child processes: a scratch folder of its own
// for their output and databases, a DDS domain of its own, and every child it started stopped at
// the end (SIGTERM, then SIGKILL). A test that failed keeps its folder, named in the test's
// output, so that a flaky failure (on CI, say) leaves its children's logs to read.
// GUIDEFLEET_BINARY is the guidefleet under test.
#pragma once

#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <tests/support/dds_domain.h>
#include <tests/support/processes.h>
#include <unistd.h>

#include <analytics/database.h>

namespace gf::testing {

class ProcessFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("gf_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
            "_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir_);
    domain_ = ExclusiveDomain();
  }
  void TearDown() override {
    for (pid_t pid : pids_) Terminate(pid);
    if (HasFailure()) {
      std::cerr << "the children's output is kept in " << dir_.string() << "\n";
      return;
    }
    std::filesystem::remove_all(dir_);
  }

  // Starts `program` with `args`; its output appended to NAME.out and NAME.err.
  pid_t StartProgram(const std::string& program, const std::string& name,
                     const std::vector<std::string>& args) {
    const pid_t pid = Spawn(program, args, Path(name + ".out"), Path(name + ".err"));
    EXPECT_GT(pid, 0) << program;
    pids_.push_back(pid);
    return pid;
  }
  // Starts guidefleet with `args`.
  pid_t Start(const std::string& name, const std::vector<std::string>& args) {
    return StartProgram(GUIDEFLEET_BINARY, name, args);
  }
  // Runs guidefleet to the end (bounded: killed after `timeout_s`); its exit status, -1 if it
  // did not exit by itself.
  int Run(const std::string& name, const std::vector<std::string>& args, double timeout_s) {
    const pid_t pid = Start(name, args);
    const int status = WaitExit(pid, timeout_s);
    std::erase(pids_, pid);
    if (status == -1) Terminate(pid);
    return status;
  }
  // Stops a child this fixture started (SIGTERM, then SIGKILL).
  void Stop(pid_t pid) {
    Terminate(pid);
    std::erase(pids_, pid);
  }
  // Stops every child.
  void StopAll() {
    for (pid_t pid : pids_) Terminate(pid);
    pids_.clear();
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::string Output(const std::string& name) const { return ReadFile(Path(name)); }
  std::string domain() const { return std::to_string(domain_); }

  // Polls NAME.err until it holds `text` (bounded); whether it did.
  bool WaitForOutput(const std::string& name, const std::string& text, double timeout_s) const {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (Output(name + ".err").find(text) == std::string::npos) {
      if (std::chrono::steady_clock::now() >= deadline) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return true;
  }
  // Polls database `db` every half second until `sql` gives at least `rows` rows, and returns
  // them; fewer (what it last gave) when `timeout_s` ran out first.
  std::vector<analytics::Row> QueryWhen(const std::string& db, const std::string& sql, size_t rows,
                                        double timeout_s) const {
    std::vector<analytics::Row> last;
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      auto opened = analytics::Database::Open(db);
      if (!opened.ok()) continue;
      auto got = (*opened)->Query(sql);
      if (!got.ok()) continue;
      last = std::move(got).value();
      if (last.size() >= rows) break;
    }
    return last;
  }

  std::filesystem::path dir_;
  uint32_t domain_ = 0;
  std::vector<pid_t> pids_;
};

}  // namespace gf::testing

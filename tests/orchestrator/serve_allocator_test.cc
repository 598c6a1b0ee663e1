// `guidefleet serve --allocator`: serve restarts itself on jemalloc (the same process id), its
// local workers do not inherit the preload, and it leaves a preload someone else chose alone
// (cli/allocator_restart.h). What a process runs on is read from /proc/PID/maps.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include "../support/dds_domain.h"
#include "../support/processes.h"
#include "../support/scratch_dir.h"

namespace gf {
namespace {

namespace fs = std::filesystem;

// Whether `pid` has a shared library whose path contains `name` mapped.
bool Maps(pid_t pid, const std::string& name) {
  return testing::ReadFile("/proc/" + std::to_string(pid) + "/maps").find(name) !=
         std::string::npos;
}

// The environment `pid` was started with, as NAME=VALUE entries.
std::vector<std::string> StartEnvironment(pid_t pid) {
  const std::string raw = testing::ReadFile("/proc/" + std::to_string(pid) + "/environ");
  std::vector<std::string> entries;
  for (size_t start = 0; start < raw.size();) {
    const size_t end = raw.find('\0', start);
    entries.push_back(raw.substr(start, end == std::string::npos ? end : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return entries;
}

// A process whose parent is `parent`, if any.
std::optional<pid_t> AChildOf(pid_t parent) {
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    // /proc/PID/stat: "pid (comm) state ppid ..."; comm may hold spaces, so read after the last
    // ')'.
    const std::string stat = testing::ReadFile(entry.path().string() + "/stat");
    const size_t close = stat.rfind(')');
    if (close == std::string::npos) continue;
    char state = 0;
    int ppid = 0;
    if (std::sscanf(stat.c_str() + close + 1, " %c %d", &state, &ppid) == 2 && ppid == parent)
      return static_cast<pid_t>(std::stoi(name));
  }
  return std::nullopt;
}

class ServeAllocatorTest : public ::testing::Test {
 protected:
  void TearDown() override {
    if (pid_ > 0) testing::Terminate(pid_);
  }

  static void SetPreload(const std::optional<std::string>& preload) {
    if (preload) {
      setenv("LD_PRELOAD", preload->c_str(), 1);
    } else {
      unsetenv("LD_PRELOAD");
    }
  }

  // Starts `guidefleet serve` with `args` on this test's database, domain and a free port, with
  // LD_PRELOAD as `preload` says (nullopt: unset).
  void StartServe(std::vector<std::string> args, const std::optional<std::string>& preload) {
    fs::remove(dir_ / "stderr");  // what the previous serve said is not this one's
    std::optional<std::string> before;
    if (const char* set = std::getenv("LD_PRELOAD")) before = set;
    SetPreload(preload);
    args.insert(args.begin(), "serve");
    args.insert(args.end(), {"--db", (dir_ / "fleet.db").string(), "--domain",
                             std::to_string(domain_), "--port", "0"});
    pid_ = testing::Spawn(GUIDEFLEET_BINARY, args, (dir_ / "stdout").string(),
                          (dir_ / "stderr").string());
    SetPreload(before);  // this test's own later children start as it did
    ASSERT_GT(pid_, 0);
  }

  std::string Err() const { return testing::ReadFile((dir_ / "stderr").string()); }

  // Polls until `condition` holds (bounded); false on timeout or when serve ended first.
  bool WaitFor(const std::function<bool()>& condition, double timeout_s) {
    return testing::WaitWhileRunning(pid_, condition, timeout_s);
  }

  // Starts serve waiting for one external worker and waits until it says so.
  void StartWaiting(std::vector<std::string> args, const std::optional<std::string>& preload) {
    args.insert(args.end(), {"--workers", "external", "--robots", "1"});
    StartServe(args, preload);
    ASSERT_TRUE(
        WaitFor([&] { return Err().find("waiting for 1 workers") != std::string::npos; }, 30.0))
        << Err();
  }

  const gf::testing::ScratchDir dir_{"gf_serve_allocator"};
  const int domain_ = static_cast<int>(gf::testing::ExclusiveDomain());
  pid_t pid_ = 0;
};

#ifdef GF_SERVE_RESTARTS_ON_JEMALLOC

TEST_F(ServeAllocatorTest, ServeRestartsOnJemallocUnderItsOwnProcessId) {
  StartWaiting({}, std::nullopt);
  EXPECT_TRUE(Maps(pid_, "libjemalloc")) << Err();
  // The process we started is the one serving: it stops on our signal, as serve does.
  kill(pid_, SIGTERM);
  EXPECT_EQ(testing::WaitExit(pid_, 10.0), 130) << Err();
  pid_ = 0;
}

TEST_F(ServeAllocatorTest, ItsLocalWorkersRunOnWhatTheyWouldHaveRunOnWithoutTheRestart) {
  StartServe({"--robots", "1"}, std::nullopt);
  std::optional<pid_t> worker;
  ASSERT_TRUE(WaitFor(
      [&] {
        worker = AChildOf(pid_);
        return worker && Maps(*worker, "libddsc");  // the worker process itself, started
      },
      60.0))
      << Err();
  EXPECT_TRUE(Maps(pid_, "libjemalloc"));
  EXPECT_FALSE(Maps(*worker, "libjemalloc"));
  for (const std::string& entry : StartEnvironment(*worker)) {
    EXPECT_NE(entry.rfind("LD_PRELOAD=", 0), 0u) << entry;
    EXPECT_NE(entry.rfind("GUIDEFLEET_PRELOAD_BEFORE_RESTART=", 0), 0u) << entry;
  }
}

TEST_F(ServeAllocatorTest, AutoLeavesAnotherPreloadAloneAndJemallocInsists) {
  // libdl: a library that changes nothing, standing for one somebody preloads on purpose.
  StartWaiting({}, "libdl.so.2");
  EXPECT_FALSE(Maps(pid_, "libjemalloc")) << Err();
  testing::Terminate(pid_);
  pid_ = 0;
  StartWaiting({"--allocator", "jemalloc"}, "libdl.so.2");
  EXPECT_TRUE(Maps(pid_, "libjemalloc")) << Err();
}

#endif  // GF_SERVE_RESTARTS_ON_JEMALLOC

TEST_F(ServeAllocatorTest, GlibcRunsAsStarted) {
  StartWaiting({"--allocator", "glibc"}, std::nullopt);
  EXPECT_FALSE(Maps(pid_, "libjemalloc")) << Err();
}

TEST_F(ServeAllocatorTest, AnUnknownAllocatorIsRefused) {
  StartServe({"--allocator", "tcmalloc"}, std::nullopt);
  EXPECT_EQ(testing::WaitExit(pid_, 10.0), 2);
  pid_ = 0;
  EXPECT_NE(Err().find("--allocator"), std::string::npos) << Err();
}

}  // namespace
}  // namespace gf

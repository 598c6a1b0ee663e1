// A scale model's plan (pure arithmetic), and CpuCaps holding a real busy process to its share of
// the CPU (skipped where this machine has no writable cgroup cpu controller).
#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <orchestrator/cpu_caps.h>
#include <orchestrator/scale_model.h>

namespace gf::orchestrator {
namespace {

using ::testing::HasSubstr;

TEST(ScaleModelTest, EightOneCoreRobotsOnTwoCoresRunFourTimesSlower) {
  auto m = PlanScaleModel(1.0, 8, 2);
  ASSERT_TRUE(m.ok()) << m.message();
  EXPECT_DOUBLE_EQ(m->share_cores, 0.25);
  EXPECT_DOUBLE_EQ(m->time_scale, 4.0);
  EXPECT_TRUE(m->on());
  // Cores enough: each robot is held to its own cores, and time runs as it does.
  m = PlanScaleModel(0.5, 2, 2);
  ASSERT_TRUE(m.ok());
  EXPECT_DOUBLE_EQ(m->share_cores, 0.5);
  EXPECT_DOUBLE_EQ(m->time_scale, 1.0);
  m = PlanScaleModel(2.0, 2, 2);
  ASSERT_TRUE(m.ok());
  EXPECT_DOUBLE_EQ(m->share_cores, 1.0);
  EXPECT_DOUBLE_EQ(m->time_scale, 2.0);
  EXPECT_FALSE(ScaleModel{}.on());
}

TEST(ScaleModelTest, ImpossibleModelsAreRefusedWithTheReason) {
  EXPECT_THAT(PlanScaleModel(0.0, 4, 2).message(), HasSubstr("more than 0 cores"));
  EXPECT_THAT(PlanScaleModel(1.0, 0, 2).message(), HasSubstr("at least one robot"));
  EXPECT_THAT(PlanScaleModel(1.0, 4, 0).message(), HasSubstr("no online core"));
  EXPECT_THAT(PlanScaleModel(8.0, 64, 2).message(), HasSubstr("256 times slower"));
}

// User plus system CPU seconds of `pid` so far (/proc/PID/stat).
double CpuSecondsOf(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  std::getline(in, text);
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string f;
  long long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && fields >> f; ++i) {
    if (i == 14) utime = std::stoll(f);
    if (i == 15) stime = std::stoll(f);
  }
  return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

TEST(CpuCapsTest, ABusyProcessIsHeldToItsShare) {
  auto created = CpuCaps::Create();
  if (!created.ok()) GTEST_SKIP() << created.message();
  std::optional<CpuCaps> caps(std::move(created).value());
  const std::filesystem::path folder = caps->folder();
  const pid_t busy = fork();
  ASSERT_GE(busy, 0);
  if (busy == 0) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (std::chrono::steady_clock::now() < end) {
    }
    _exit(0);
  }
  const core::Status capped = caps->Cap(busy, "busy", 0.2);
  const double cpu0 = CpuSecondsOf(busy);
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const double used = CpuSecondsOf(busy) - cpu0;
  kill(busy, SIGKILL);
  waitpid(busy, nullptr, 0);
  ASSERT_TRUE(capped.ok()) << capped.message();
  // Uncapped it would use a whole core (1 s); held to 0.2 cores, about 0.2 s (the bandwidth
  // controller's 100 ms periods make it 0.1-0.3).
  EXPECT_LT(used, 0.4);
  EXPECT_GT(used, 0.05);
  EXPECT_TRUE(std::filesystem::exists(folder / "busy"));
  caps.reset();  // removes the cgroups: their process is gone
  EXPECT_FALSE(std::filesystem::exists(folder)) << folder;
}

}  // namespace
}  // namespace gf::orchestrator

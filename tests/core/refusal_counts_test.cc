// Refusals counted by kind, and logged the first 20 times, then every 100th
// (core/refusal_counts.h).
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <core/refusal_counts.h>

namespace gf::core {
namespace {

TEST(RefusalCountsTest, CountsEachKindAndLogsABoundedTrace) {
  RefusalCounts counts;
  int logged = 0;
  for (int i = 0; i < 1000; ++i) logged += RefusalCounts::WorthLogging(counts.Count("token"));
  EXPECT_EQ(counts.Count("host"), 1u);
  EXPECT_EQ(logged, 20 + 10);  // 1-20, then 100, 200, ..., 1000
  EXPECT_EQ(counts.counts().at("token"), 1000u);
  EXPECT_EQ(counts.counts().at("host"), 1u);
}

TEST(RefusalCountsTest, CountsFromManyThreadsAddUp) {
  RefusalCounts counts;
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      for (int i = 0; i < 1000; ++i) counts.Count("rate");
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(counts.counts().at("rate"), 4000u);
}

}  // namespace
}  // namespace gf::core

#include <gtest/gtest.h>

#include <orchestrator/time_left.h>

namespace gf::orchestrator {
namespace {

TEST(TimeLeftTest, RunningJobsEndWhenTheirBudgetsDo) {
  // The last running job has 6 s of its 300 s left; nothing waits.
  EXPECT_DOUBLE_EQ(EstimateTimeLeft({{294.0, 300.0}, {10.0, 300.0}}, 0, 3, 4, 300.0, 300.0), 290.0);
  EXPECT_DOUBLE_EQ(EstimateTimeLeft({}, 0, 4, 4, 300.0, 300.0), 0.0);
}

TEST(TimeLeftTest, WaitingJobsRunInWavesAtTheObservedPace) {
  // 2 workers finished 4 jobs in 100 s: 50 s a job; 3 waiting jobs are two waves.
  EXPECT_DOUBLE_EQ(EstimateTimeLeft({{20.0, 60.0}}, 3, 4, 2, 100.0, 60.0), 40.0 + 2 * 50.0);
  // Before anything finished, a waiting job may take its whole limit; never more.
  EXPECT_DOUBLE_EQ(EstimateTimeLeft({{0.0, 300.0}}, 1, 0, 1, 5.0, 300.0), 600.0);
  EXPECT_DOUBLE_EQ(EstimateTimeLeft({}, 1, 1, 1, 1000.0, 300.0), 300.0);
}

}  // namespace
}  // namespace gf::orchestrator

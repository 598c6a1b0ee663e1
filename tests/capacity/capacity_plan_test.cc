// The capacity plan: its grid, and "operators needed" as the fewest operators that meet the target.
#include <capacity/capacity_plan.h>
#include <capacity/capacity_text.h>
#include <gtest/gtest.h>

namespace gf::capacity {
namespace {

PlanOptions Small() {
  PlanOptions o;
  o.robots = {1, 4, 16};
  o.operators = {1, 2, 4};
  o.policies = {operator_queue::Policy::kFifo, operator_queue::Policy::kRobotRoundRobin};
  o.idle_target_s = 14.8;
  o.max_operators = 16;
  return o;
}

TEST(CapacityPlanTest, TheGridHasEveryFleetWithNoMoreOperatorsThanRobots) {
  const CapacityPlan plan = PlanCapacity(StatedWorkload(1), Small());
  // N = 1: M = 1; N = 4 and 16: M = 1, 2, 4; two policies each.
  EXPECT_EQ(plan.cells.size(), 2u * (1 + 3 + 3));
  for (const PlanCell& c : plan.cells) {
    EXPECT_LE(c.operators, c.robots);
    EXPECT_EQ(c.simulated, c.offered_load <= plan.options.max_load);
  }
  EXPECT_EQ(plan.needed.size(), 2u * 3);
  EXPECT_GT(plan.workload.fan_out, 1.0);
}

TEST(CapacityPlanTest, OperatorsNeededIsTheFewestThatMeetTheTarget) {
  const Workload w = StatedWorkload(1);
  const PlanOptions o = Small();
  const CapacityPlan plan = PlanCapacity(w, o);
  for (const OperatorsNeeded& need : plan.needed) {
    ASSERT_GT(need.operators, 0) << need.robots;
    const SimulationResult at =
        Simulate(w, PlanSimulation(o, need.robots, need.operators, need.policy));
    EXPECT_LE(at.paper_idle_per_run_s, o.idle_target_s);
    EXPECT_DOUBLE_EQ(at.paper_idle_per_run_s, need.at.paper_idle_per_run_s);
    if (need.operators > 1) {
      const SimulationResult fewer =
          Simulate(w, PlanSimulation(o, need.robots, need.operators - 1, need.policy));
      EXPECT_GT(fewer.paper_idle_per_run_s, o.idle_target_s) << need.robots;
    }
  }
  // Sixteen of the paper's robots need more than one operator.
  EXPECT_GT(plan.needed.back().operators, 1);
}

TEST(CapacityPlanTest, AFleetBeyondTheOperatorLimitSaysSo) {
  PlanOptions o = Small();
  o.robots = {64};
  o.operators = {1};
  o.max_operators = 2;
  o.idle_target_s = 1.0;
  const CapacityPlan plan = PlanCapacity(StatedWorkload(1), o);
  ASSERT_EQ(plan.needed.size(), 2u);
  EXPECT_EQ(plan.needed[0].operators, 0);
  EXPECT_TRUE(plan.needed[0].overloaded);
  EXPECT_FALSE(plan.cells[0].simulated);  // 64 robots on one operator: overloaded
  const std::string text = PlanText(plan);
  EXPECT_NE(text.find("> 2"), std::string::npos);
  EXPECT_NE(text.find("overloaded"), std::string::npos);
  EXPECT_NE(PlanCsv(plan).find("64,1,fifo,"), std::string::npos);
}

TEST(CapacityPlanTest, AFigureDoesNotDependOnTheRestOfTheGrid) {
  PlanOptions one = Small();
  one.robots = {4};
  one.operators = {2};
  one.policies = {operator_queue::Policy::kFifo};
  const CapacityPlan alone = PlanCapacity(StatedWorkload(1), one);
  const CapacityPlan grid = PlanCapacity(StatedWorkload(1), Small());
  double in_grid = -1.0;
  for (const PlanCell& c : grid.cells) {
    if (c.robots == 4 && c.operators == 2 && c.policy == operator_queue::Policy::kFifo) {
      in_grid = c.result.idle_per_run_s;
    }
  }
  ASSERT_EQ(alone.cells.size(), 1u);
  EXPECT_DOUBLE_EQ(alone.cells[0].result.idle_per_run_s, in_grid);
}

}  // namespace
}  // namespace gf::capacity

// The capacity simulation over the real operator queue: exact figures on fixed workloads, the
// cores robots share, determinism, and the directions figures must move in.
#include <capacity/fleet_simulation.h>
#include <gtest/gtest.h>

namespace gf::capacity {
namespace {

// Every run: work 10 s, ask, work 10 s, ask, work 10 s; every decision 2 s, picked up at once.
Workload Fixed(double decision_s = 2.0, double pickup_s = 0.0) {
  Workload w;
  w.source = "fixed";
  w.runs = {RunScript{{10.0, 10.0, 10.0}, true}};
  w.decision_s = {decision_s};
  w.pickup_s = {pickup_s};
  return w;
}

SimulationOptions Lockstep(int robots, int operators, int groups = 1) {
  SimulationOptions o;
  o.robots = robots;
  o.operators = operators;
  o.groups = groups;
  return o;
}

TEST(FleetSimulationTest, OneRobotWaitsOnlyForItsOperatorsDecisions) {
  const SimulationResult r = Simulate(Fixed(2.0, 0.5), Lockstep(1, 1, 3));
  EXPECT_EQ(r.runs, 3);
  EXPECT_EQ(r.requests, 6);
  EXPECT_DOUBLE_EQ(r.idle_per_run_s, 2 * 2.5);        // pickup and decision, twice
  EXPECT_DOUBLE_EQ(r.paper_idle_per_run_s, 2 * 0.5);  // the paper's idle leaves the decision out
  EXPECT_DOUBLE_EQ(r.elapsed_s, 3 * (30.0 + 5.0));
  EXPECT_DOUBLE_EQ(r.utilisation, 12.0 / 105.0);
  EXPECT_DOUBLE_EQ(r.wait_p50_s, 2.5);
}

TEST(FleetSimulationTest, RobotsAskingTogetherWaitInTurn) {
  // Three robots ask at 10 s; the operator answers them at 12, 14 and 16 s; they ask again 10 s
  // after each answer (22, 24, 26) and are served as they come, without waiting for each other.
  const SimulationResult r = Simulate(Fixed(), Lockstep(3, 1));
  EXPECT_EQ(r.runs, 3);
  EXPECT_EQ(r.requests, 6);
  // Waits: 2, 4, 6 and then 2, 2, 2: 18 s over 3 runs.
  EXPECT_DOUBLE_EQ(r.idle_per_run_s, 6.0);
  EXPECT_DOUBLE_EQ(r.paper_idle_per_run_s, 2.0);  // (0 + 2 + 4) over 3 runs
  EXPECT_EQ(r.longest_queue, 3);
  // Two operators: the third robot waits for the first free one.
  const SimulationResult two = Simulate(Fixed(), Lockstep(3, 2));
  EXPECT_DOUBLE_EQ(two.idle_per_run_s, (2 + 2 + 4 + 2 + 2 + 2) / 3.0);
}

TEST(FleetSimulationTest, RobotsSharingCoresWorkMoreSlowly) {
  // Two robots' 10 s of work on one core take 20 s each.
  SimulationOptions shared = Lockstep(2, 2);
  shared.cores = 1;
  const SimulationResult r = Simulate(Fixed(), shared);
  EXPECT_DOUBLE_EQ(r.elapsed_s, 3 * 20.0 + 2 * 2.0);
  const SimulationResult own = Simulate(Fixed(), Lockstep(2, 2));
  EXPECT_DOUBLE_EQ(own.elapsed_s, 30.0 + 2 * 2.0);
}

Workload Varied() {
  Workload w;
  w.source = "varied";
  for (int i = 0; i < 20; ++i) {
    RunScript s;
    for (int k = 0; k <= i % 6; ++k) s.work_s.push_back(5.0 + (i * 7 + k * 13) % 30);
    s.success = i % 3 != 0;
    w.runs.push_back(s);
    w.decision_s.push_back(1.0 + (i * 5) % 7);
    w.pickup_s.push_back(0.1 * (i % 4));
  }
  return w;
}

SimulationOptions Open(int robots, int operators, uint64_t seed = 1) {
  SimulationOptions o;
  o.robots = robots;
  o.operators = operators;
  o.measured_runs = 160;
  o.seed = seed;
  return o;
}

TEST(FleetSimulationTest, TheSameSeedGivesTheSameFleet) {
  const SimulationResult a = Simulate(Varied(), Open(8, 1, 3));
  const SimulationResult b = Simulate(Varied(), Open(8, 1, 3));
  const SimulationResult c = Simulate(Varied(), Open(8, 1, 4));
  EXPECT_EQ(a.requests, b.requests);
  EXPECT_DOUBLE_EQ(a.idle_per_run_s, b.idle_per_run_s);
  EXPECT_DOUBLE_EQ(a.elapsed_s, b.elapsed_s);
  EXPECT_NE(a.idle_per_run_s, c.idle_per_run_s);
  EXPECT_GE(a.runs, 100);  // about 160 measured: fewer, as the robots wait
}

TEST(FleetSimulationTest, MoreRobotsWaitLongerAndMoreOperatorsShorter) {
  const Workload w = Varied();
  const double idle_2 = Simulate(w, Open(2, 1)).idle_per_run_s;
  const double idle_8 = Simulate(w, Open(8, 1)).idle_per_run_s;
  const SimulationResult saturated = Simulate(w, Open(32, 1));
  EXPECT_LT(idle_2, idle_8);
  EXPECT_LT(idle_8, saturated.idle_per_run_s);
  EXPECT_GT(saturated.utilisation, 0.9);  // one operator cannot keep up with 32 such robots
  const SimulationResult four = Simulate(w, Open(32, 4));
  EXPECT_LT(four.idle_per_run_s, saturated.idle_per_run_s);
  EXPECT_GT(four.successes_per_hour, saturated.successes_per_hour);
}

TEST(FleetSimulationTest, ThePolicyIsTheQueuesOwn) {
  // Round robin serves the robots in turn; first come first served lets the fastest robots ask
  // again and again. With one operator overloaded, the policies' waits differ.
  const Workload w = Varied();
  SimulationOptions fifo = Open(24, 1);
  SimulationOptions rr = fifo;
  rr.policy = operator_queue::Policy::kRobotRoundRobin;
  const SimulationResult a = Simulate(w, fifo);
  const SimulationResult b = Simulate(w, rr);
  EXPECT_NE(a.wait_p90_s, b.wait_p90_s);
}

}  // namespace
}  // namespace gf::capacity

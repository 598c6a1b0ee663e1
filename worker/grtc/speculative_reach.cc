#include <core/clock.h>
#include <worker/grtc/speculative_reach.h>
#include <worker/planning/kinodynamic_planner.h>

namespace gf::worker::grtc {

SpeculativeReach::SpeculativeReach(const sim::WorldModel& model,
                                   const planning::PlannerSettings& settings,
                                   const sim::WorldState& from, double budget_s, uint64_t call_seed)
    : started_s_(core::WallSeconds()) {
  planning::PlannerSettings exact_only = settings;
  exact_only.accept_approximate = false;
  thread_ = std::thread([this, &model, exact_only, from, budget_s, call_seed] {
    planning::KinodynamicPlanner planner(model, exact_only);
    planning::StopCondition stop;
    stop.clock = core::BudgetClock::kWall;
    stop.budget_s = budget_s;
    stop.cancel = &cancel_;
    result_ = planner.Solve(from, planning::ReachGoal{}, stop, call_seed);
    if (result_.status == planning::PlanStatus::kExact) found_ = true;
  });
}

SpeculativeReach::~SpeculativeReach() {
  if (thread_.joinable()) Stop();
}

planning::PlanResult SpeculativeReach::Stop() {
  cancel_ = true;
  if (thread_.joinable()) thread_.join();
  wall_s_ = core::WallSeconds() - started_s_;
  return result_;
}

}  // namespace gf::worker::grtc

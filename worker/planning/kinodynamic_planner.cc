#include <ompl/base/ProblemDefinition.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>

#include <core/clock.h>
#include <worker/planning/kinodynamic_planner.h>
#include <worker/planning/ompl_goals.h>
#include <worker/planning/world_state_space.h>

namespace gf::worker::planning {
namespace {

namespace ob = ompl::base;
namespace oc = ompl::control;

using StateType = WorldStateSpace::StateType;

// OMPL's planners draw from their own RNG member; these seed it instead of letting it take the
// next seed of OMPL's process-wide sequence.
class SeededRrt : public oc::RRT {
 public:
  SeededRrt(const oc::SpaceInformationPtr& si, uint64_t seed) : oc::RRT(si) {
    rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed));
  }
};

class SeededKpiece : public oc::KPIECE1 {
 public:
  SeededKpiece(const oc::SpaceInformationPtr& si, uint64_t seed) : oc::KPIECE1(si) {
    rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed));
  }
};

uint64_t MixSeed(uint64_t a, uint64_t b) {
  uint64_t z = a * 0x9E3779B97F4A7C15ULL + b + 0x632BE59BD9B4E019ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// OMPL logs to stdout by default; guidefleet keeps stdout for results.
struct QuietOmpl {
  QuietOmpl() { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

}  // namespace

KinodynamicPlanner::KinodynamicPlanner(const sim::WorldModel& model, PlannerSettings settings)
    : model_(model), settings_(settings), world_(std::make_unique<sim::World>(model)) {
  static const QuietOmpl quiet;
}

KinodynamicPlanner::~KinodynamicPlanner() = default;

PlanResult KinodynamicPlanner::Solve(const sim::WorldState& start, const Goal& goal,
                                     const StopCondition& stop, uint64_t call_seed) {
  const core::Stopwatch watch;
  PlanResult result;
  world_->SetState(start);
  if (const sim::Validity v = world_->CheckValidity(); !v.ok()) {
    result.status = PlanStatus::kInvalidStart;
    result.problem = v.Describe(model_.scene());
    return result;
  }
  const uint64_t seed = MixSeed(settings_.seed, call_seed);
  std::optional<size_t> tracked;
  if (const auto* push = std::get_if<PushGoal>(&goal)) tracked = push->object;

  auto space = std::make_shared<WorldStateSpace>(model_, start, tracked, seed);
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, 3);
  ob::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) {
    const double limit = i < 2 ? settings_.max_speed : settings_.max_turn_rate;
    bounds.setLow(i, -limit);
    bounds.setHigh(i, limit);
  }
  controls->setBounds(bounds);
  controls->setControlSamplerAllocator([seed](const oc::ControlSpace* cs) {
    return std::make_shared<SeededControlSampler>(cs, seed);
  });
  auto si = std::make_shared<oc::SpaceInformation>(space, controls);
  auto propagator = std::make_shared<WorldPropagator>(si, *world_);
  si->setStatePropagator(propagator);
  si->setStateValidityChecker([](const ob::State* s) { return s->as<StateType>()->valid; });
  si->setPropagationStepSize(settings_.control_step_s);
  si->setMinMaxControlDuration(settings_.min_steps, settings_.max_steps);
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::State* first = si->allocState();
  first->as<StateType>()->world = start;
  pdef->addStartState(first);
  si->freeState(first);
  pdef->setGoal(std::make_shared<WorldGoal>(si, space.get(), goal, seed));

  ob::PlannerPtr planner;
  if (settings_.kind == PlannerKind::kRrt) {
    auto rrt = std::make_shared<SeededRrt>(si, seed);
    rrt->setGoalBias(settings_.goal_bias);
    planner = rrt;
  } else {
    auto kpiece = std::make_shared<SeededKpiece>(si, seed);
    kpiece->setGoalBias(settings_.goal_bias);
    kpiece->setProjectionEvaluator(
        std::make_shared<RobotProjection>(space.get(), settings_.kpiece_cell));
    planner = kpiece;
  }
  planner->setProblemDefinition(pdef);
  planner->setup();

  bool cancelled = false;
  double next_progress = 1.0;
  const core::Stopwatch budget;
  const ob::PlannerTerminationCondition ptc([&]() {
    ++result.iterations;
    if (stop.max_iterations != 0 && result.iterations > stop.max_iterations) return true;
    if (stop.cancel != nullptr && stop.cancel->load(std::memory_order_relaxed)) {
      cancelled = true;
      return true;
    }
    const double used = budget.Elapsed(stop.clock);
    if (stop.on_progress && used >= next_progress) {
      stop.on_progress(used);
      next_progress = used + 1.0;
    }
    return used >= stop.budget_s;
  });
  planner->solve(ptc);
  result.counts = propagator->counts();

  const bool exact = pdef->hasExactSolution();
  const bool approximate = !exact && pdef->hasApproximateSolution();
  if (exact || approximate) result.goal_distance = pdef->getSolutionDifference();
  if (exact || (approximate && settings_.accept_approximate)) {
    const auto* path = pdef->getSolutionPath()->as<oc::PathControl>();
    for (unsigned int i = 0; i < path->getControlCount(); ++i) {
      const double* u = path->getControl(i)->as<oc::RealVectorControlSpace::ControlType>()->values;
      result.plan.controls.push_back({{u[0], u[1], u[2]}, path->getControlDuration(i)});
    }
    result.plan.end = path->getState(static_cast<unsigned int>(path->getStateCount() - 1))
                          ->as<StateType>()
                          ->world;
    result.status = exact ? PlanStatus::kExact : PlanStatus::kApproximate;
    result.problem = ReplayProblem(model_, start, result.plan, goal, exact);
    if (!result.problem.empty()) result.status = PlanStatus::kRejectedOnReplay;
  } else {
    result.status = cancelled ? PlanStatus::kCancelled : PlanStatus::kNoSolution;
  }
  result.wall_s = watch.wall_s();
  result.cpu_s = watch.cpu_s();
  return result;
}

std::string ReplayProblem(const sim::WorldModel& model, const sim::WorldState& start,
                          const Plan& plan, const Goal& goal, bool require_goal) {
  sim::World replay(model);
  replay.SetState(start);
  for (size_t i = 0; i < plan.controls.size(); ++i) {
    const sim::PropagateResult r =
        replay.Propagate(plan.controls[i].control, plan.controls[i].duration_s);
    if (!r.validity.ok()) {
      return "replay: control " + std::to_string(i + 1) + " of " +
             std::to_string(plan.controls.size()) + ": " + r.validity.Describe(model.scene());
    }
  }
  if (require_goal) {
    const double distance = GoalDistance(replay, goal);
    if (distance > 0.0) {
      return "replay: the plan ends " + std::to_string(distance) + " m short of the " +
             std::string(GoalName(goal)) + " goal";
    }
  }
  return {};
}

}  // namespace gf::worker::planning

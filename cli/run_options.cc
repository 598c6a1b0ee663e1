#include <utility>

#include <cli/positive.h>
#include <cli/run_options.h>
#include <worker/planning/planning_problem.h>

namespace gf::cli {

void RunOptions::Register(CLI::App& app, bool with_planner) {
  if (with_planner) {
    app.add_option("--planner", planner, "Low-level planner")
        ->check(CLI::IsMember(core::kPlannerNames.Names()))
        ->capture_default_str();
  }
  app.add_option("--time-limit", time_limit_s,
                 "T_overall: seconds for the whole run, guidance included")
      ->check(kPositive)
      ->capture_default_str();
  app.add_option("--push-time-limit", push_time_limit_s,
                 "T_pushing: seconds for each approach and push call")
      ->check(kPositive)
      ->capture_default_str();
  app.add_option("--budget-clock", budget_clock,
                 "Clock the budgets run on: wall, or the planning thread's cpu")
      ->check(CLI::IsMember(core::kBudgetClockNames.Names()))
      ->capture_default_str();
  app.add_option("--seed", seed, "Seed of every random choice (recorded with the result)")
      ->capture_default_str();
  app.add_option("--threads", threads, "Threads planning approaching states in parallel")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  app.add_option(
      "--iterations", iterations,
      "Limit each planning call to this many iterations instead of time (bit-reproducible runs)");
  app.add_option("--control-duration", control_step_s, "Seconds each control is held")
      ->check(CLI::Range(0.05, 5.0))
      ->capture_default_str();
  app.add_option("--friction-scale", friction_scale,
                 "Reality gap: execution friction = scene friction x this")
      ->check(kPositive)
      ->capture_default_str();
  app.add_option("--mass-scale", mass_scale, "Reality gap: execution masses = scene masses x this")
      ->check(kPositive)
      ->capture_default_str();
  app.add_option("--pose-noise", pose_noise_m,
                 "Reality gap: observation noise on object positions (m, sd)")
      ->check(CLI::Range(0.0, 0.05))
      ->capture_default_str();
  app.add_option("--physics", physics,
                 "Physics the planners simulate with: fast (ours, dt 6.25 ms) or authors (the "
                 "prototype's dt 1 ms, exact contacts); recorded with each run")
      ->check(CLI::IsMember(core::kPhysicsNames.Names()))
      ->capture_default_str();
  app.add_option("--execution", execution,
                 "How the simulated robot executes: fast, or realtime (a push takes as long as a "
                 "real one; execution never counts against the time limit)")
      ->check(CLI::IsMember(core::kExecutionPaceNames.Names()))
      ->capture_default_str();
  app.add_option("--hand", hand,
                 "The robot's hand, instead of the scene's (prototype unless the scene names "
                 "one): " +
                     core::kHandNames.List() + "; recorded with each run")
      ->check(CLI::IsMember(core::kHandNames.Names()));
  app.add_option("--reach-first", reach_first_s,
                 "Seconds to try the reach from the start before asking a guidance source for "
                 "anything (not none); an exact reach is executed at once. 0: off")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
}

sim::PhysicsSettings RunOptions::Physics() const {
  return sim::PhysicsSettings::Of(
      core::kPhysicsNames.Parse(physics).value_or(core::PhysicsKind::kFast));
}

core::Scene WithHandNamed(core::Scene scene, const std::string& hand) {
  if (auto kind = core::kHandNames.Parse(hand)) scene.hand = *kind;
  return scene;
}

core::Scene RunOptions::WithHand(core::Scene scene) const {
  return WithHandNamed(std::move(scene), hand);
}

worker::grtc::GrtcOptions RunOptions::ToGrtc(const std::string& planner_name,
                                             uint64_t run_seed) const {
  worker::grtc::GrtcOptions o;
  o.planner =
      worker::planning::ParsePlanner(planner_name).value_or(worker::planning::PlannerKind::kRrt);
  o.time_limit_s = time_limit_s;
  o.push_time_limit_s = push_time_limit_s;
  o.clock = core::kBudgetClockNames.Parse(budget_clock).value_or(core::BudgetClock::kWall);
  o.seed = run_seed;
  o.threads = threads;
  o.max_iterations_per_call = iterations;
  o.control_step_s = control_step_s;
  o.reality_gap.friction_scale = friction_scale;
  o.reality_gap.mass_scale = mass_scale;
  o.reality_gap.pose_noise_m = pose_noise_m;
  o.reality_gap.seed = run_seed;
  o.execution = core::kExecutionPaceNames.Parse(execution).value_or(core::ExecutionPace::kFast);
  o.reach_first_s = reach_first_s;
  return o;
}

}  // namespace gf::cli

// The options that `guidefleet plan` and `guidefleet bench planners` share: planner limits, budget
// clock, seeds, threads, the reality gap, the physics and the robot's hand. Registered once, read
// into a GrtcOptions, a PhysicsSettings and the scene.
#pragma once

#include <string>

#include <CLI/CLI.hpp>
#include <core/scene.h>
#include <sim/physics_settings.h>
#include <worker/grtc/grtc.h>

namespace gf::cli {

// `scene` with the hand named `hand` (core::kHandNames); unchanged when `hand` is empty. A --hand
// option, checked against the names, is the only caller.
core::Scene WithHandNamed(core::Scene scene, const std::string& hand);

struct RunOptions {
  std::string planner = "rrt";
  double time_limit_s = 300.0;
  double push_time_limit_s = 10.0;
  std::string budget_clock = "wall";
  uint64_t seed = 1;
  int threads = 1;
  uint64_t iterations = 0;
  double control_step_s = 1.0;
  double friction_scale = 1.0;
  double mass_scale = 1.0;
  double pose_noise_m = 0.0;
  std::string physics = "fast";
  std::string execution = "fast";  // core::kExecutionPaceNames: a simulated robot's pace
  std::string hand;                // empty: the scene's own
  double reach_first_s = 0.0;      // GrtcOptions::reach_first_s

  // The physics settings the planners simulate with (--physics).
  sim::PhysicsSettings Physics() const;
  // `scene` with --hand's hand when one was given.
  core::Scene WithHand(core::Scene scene) const;

  // `with_planner`: whether --planner is registered (bench takes a list instead).
  void Register(CLI::App& app, bool with_planner);
  worker::grtc::GrtcOptions ToGrtc(const std::string& planner_name, uint64_t seed) const;
};

}  // namespace gf::cli

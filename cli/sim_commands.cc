// guidefleet sim push | fidelity
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <cli/commands.h>
#include <cli/run_options.h>
#include <sim/builtin_scenes.h>
#include <sim/fidelity.h>
#include <sim/push_cases.h>
#include <sim/scene_render.h>
#include <sim/world.h>

namespace gf::cli {
namespace {

constexpr double kMovedThreshold_m = 0.001;

sim::PhysicsSettings Physics(const std::string& name) {
  return name == "authors" ? sim::PhysicsSettings::Authors() : sim::PhysicsSettings::Fast();
}

struct PushArgs {
  std::string scene = "builtin:paper-s1";
  std::string object;
  double distance_m = 0.06;
  std::string physics = "fast";
  std::string out = "push.svg";
};

// The object nearest the robot's start that is not the goal, or the goal if it is alone.
size_t DefaultTarget(const core::Scene& scene) {
  size_t best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const double d = (scene.objects[i].pose.position() - scene.robot.position()).norm();
    if (!scene.objects[i].goal && d < best_distance) {
      best = i;
      best_distance = d;
    }
  }
  return best;
}

int RunPush(const PushArgs& args) {
  const core::Result<core::Scene> scene = sim::LoadSceneSpec(args.scene);
  if (!scene.ok()) {
    fmt::print(stderr, "{}\n", scene.message());
    return 1;
  }
  size_t target = DefaultTarget(*scene);
  if (!args.object.empty()) {
    const auto found = core::FindObject(*scene, args.object);
    if (!found) {
      std::vector<std::string_view> names;
      for (const auto& o : scene->objects) names.push_back(o.name);
      fmt::print(stderr, "guidefleet sim push: {} has no object '{}'; its objects are {}\n",
                 scene->name, args.object, fmt::join(names, ", "));
      return 2;
    }
    target = *found;
  }
  const sim::PhysicsSettings settings = Physics(args.physics);
  auto model = sim::WorldModel::Create(*scene, settings);
  if (!model.ok()) {
    fmt::print(stderr, "guidefleet sim push: {}\n", model.message());
    return 1;
  }
  sim::World world(**model);
  const sim::PushCase push = sim::MakeStraightPush(*scene, target, args.distance_m);
  double motion_s = 0.0;
  for (const auto& segment : push.segments) motion_s += segment.duration_s;

  const auto goal = core::GoalIndex(*scene);
  fmt::print("scene {} ({}): {} objects, goal {}\n", args.scene, scene->name, scene->objects.size(),
             goal ? scene->objects[*goal].name : "none");
  fmt::print("physics: {}\n", settings.Describe());
  fmt::print(
      "push: face into the shelf, line up with {}, drive in and push it {:.1f} cm ({:.1f} s at 0.1 "
      "m/s)\n",
      scene->objects[target].name, 100.0 * args.distance_m, motion_s);

  const auto started = std::chrono::steady_clock::now();
  const sim::PushOutcome outcome = sim::RunPush(world, push);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  fmt::print("simulated {:.2f} s in {:.3f} s of wall time ({} steps, {:.0f}x real time); {}\n",
             outcome.steps * settings.timestep_s, wall_s, outcome.steps,
             outcome.steps * settings.timestep_s / wall_s,
             outcome.validity.ok() ? "every state stayed valid"
                                   : "stopped: " + outcome.validity.Describe(*scene));

  std::vector<core::Pose2> before;
  for (const auto& o : scene->objects) before.push_back(o.pose);
  fmt::print("what moved (more than {:.0f} mm):\n", 1000.0 * kMovedThreshold_m);
  fmt::print("  {:<8} {:>20} {:>20} {:>9} {:>9}\n", "object", "from (x, y) m", "to (x, y) m",
             "moved", "turned");
  size_t moved = 0;
  for (size_t i = 0; i < scene->objects.size(); ++i) {
    const core::Pose2 a = before[i], b = outcome.final_poses[i];
    const double d = std::hypot(b.x - a.x, b.y - a.y);
    if (d < kMovedThreshold_m) continue;
    ++moved;
    fmt::print("  {:<8} {:>20} {:>20} {:>6.1f} cm {:>5.1f} deg\n", scene->objects[i].name,
               fmt::format("({:.4f}, {:.4f})", a.x, a.y), fmt::format("({:.4f}, {:.4f})", b.x, b.y),
               100.0 * d, core::WrapAngle(b.yaw - a.yaw) * 180.0 / std::numbers::pi);
  }
  if (moved == 0) fmt::print("  nothing\n");
  fmt::print(
      "gripper: ({:.4f}, {:.4f}, yaw {:.3f}) -> ({:.4f}, {:.4f}, yaw {:.3f}); goal in gripper: "
      "{}\n",
      scene->robot.x, scene->robot.y, scene->robot.yaw, outcome.robot_end.x, outcome.robot_end.y,
      outcome.robot_end.yaw, world.GoalInGripper() ? "yes" : "no");

  sim::RenderOptions picture;
  picture.title = fmt::format("{}: pushing {} {:.0f} cm", scene->name, scene->objects[target].name,
                              100.0 * args.distance_m);
  picture.object_poses = outcome.final_poses;
  picture.robot = outcome.robot_end;
  picture.before_poses = before;
  picture.robot_path = outcome.robot_path;
  if (const core::Status written = sim::WriteSceneImage(*scene, picture, args.out); !written.ok()) {
    fmt::print(stderr, "guidefleet sim push: {}\n", written.message());
    return 1;
  }
  fmt::print("picture (before dashed, after solid, gripper path): {}\n", args.out);
  return 0;
}

struct FidelityArgs {
  std::vector<std::string> scenes;
  size_t pushes_per_scene = 10;
  uint64_t seed = 100;
  double timestep_s = 0.0;  // 0: the fast settings' own
  bool exact_contacts = false;
  std::string hand;  // empty: the scenes' own
};

int RunFidelity(const FidelityArgs& args) {
  std::vector<std::string> specs = args.scenes;
  if (specs.empty()) specs = sim::BuiltinSceneSpecs("paper");
  std::vector<core::Scene> scenes;
  for (const std::string& spec : specs) {
    auto scene = sim::LoadSceneSpec(spec);
    if (!scene.ok()) {
      fmt::print(stderr, "{}\n", scene.message());
      return 1;
    }
    scenes.push_back(WithHandNamed(std::move(scene).value(), args.hand));
  }
  sim::PhysicsSettings candidate = sim::PhysicsSettings::Fast();
  if (args.timestep_s > 0.0) candidate.timestep_s = args.timestep_s;
  if (args.exact_contacts) candidate.sphere_proxies = false;
  fmt::print(
      "candidate: {}\nreference: {} (and at dt 0.0005, and with the robot start nudged 0.5 mm)\n",
      candidate.Describe(), sim::PhysicsSettings::Authors().Describe());
  spdlog::info("running up to {} pushes on each of {} scenes...", args.pushes_per_scene,
               scenes.size());
  const sim::FidelityReport report =
      sim::CompareToAuthors(scenes, candidate, args.pushes_per_scene, args.seed);
  fmt::print("  {:<12} {:>7} {:>10} {:>14} {:>12}\n", "scene", "object", "moved", "reference +-",
             "error");
  for (const auto& c : report.cases) {
    fmt::print("  {:<12} {:>7} {:>7.1f} cm {:>11.1f} mm {:>9.1f} mm{}\n", c.scene, c.target_object,
               100.0 * c.largest_motion_m, 1000.0 * c.reference_self_error_m,
               1000.0 * c.candidate_error_m, c.well_conditioned() ? "" : "  (ill-conditioned)");
  }
  fmt::print("{} pushes, {} well-conditioned (reference reproduces itself within {:.1f} mm)\n",
             report.cases.size(), report.well_conditioned, 1000.0 * sim::kConditionedTolerance);
  fmt::print("well-conditioned pushes within {:.0f} cm: {} of {}\n",
             100.0 * sim::kFidelityTolerance, report.well_conditioned_within_tolerance,
             report.well_conditioned);
  fmt::print("largest error, well-conditioned pushes: {:.1f} mm; all pushes: {:.1f} mm\n",
             1000.0 * report.worst_conditioned_error_m, 1000.0 * report.worst_error_m);
  fmt::print("wall time: reference {:.2f} s, candidate {:.2f} s ({:.1f}x)\n",
             report.reference_seconds, report.candidate_seconds,
             report.reference_seconds / report.candidate_seconds);
  return 0;
}

}  // namespace

void RegisterSimCommands(CLI::App& root, int& exit_code) {
  CLI::App* sim_cmd = root.add_subcommand("sim", "Drive the MuJoCo shelf world directly");
  sim_cmd->require_subcommand(1);

  auto push_args = std::make_shared<PushArgs>();
  CLI::App* push = sim_cmd->add_subcommand(
      "push", "Simulate a short scripted push on a scene, print what moved and draw it");
  push->add_option("scene", push_args->scene,
                   "Scene file, or builtin:paper-s1 ... builtin:paper-s10")
      ->capture_default_str();
  push->add_option("--object", push_args->object,
                   "Object to push (default: the non-goal object nearest the robot)");
  push->add_option("--distance", push_args->distance_m, "How far to push it (m)")
      ->check(CLI::Range(0.0, 0.5))
      ->capture_default_str();
  push->add_option("--physics", push_args->physics,
                   "Physics settings: fast (the project's) or authors (dt 0.001)")
      ->check(CLI::IsMember({"fast", "authors"}))
      ->capture_default_str();
  push->add_option("-o,--out", push_args->out, "Picture of the push, .svg or .png")
      ->capture_default_str();
  push->callback([push_args, &exit_code] { exit_code = RunPush(*push_args); });

  auto fid_args = std::make_shared<FidelityArgs>();
  CLI::App* fidelity = sim_cmd->add_subcommand(
      "fidelity",
      "Compare the fast physics settings with the authors' on a fixed set of seeded pushes");
  fidelity->add_option("scenes", fid_args->scenes,
                       "Scene files or builtin:NAME (default: the ten paper scenes)");
  fidelity
      ->add_option("--pushes-per-scene", fid_args->pushes_per_scene,
                   "At most this many pushes per scene")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  fidelity->add_option("--seed", fid_args->seed, "Seed of the pushes")->capture_default_str();
  fidelity
      ->add_option("--timestep", fid_args->timestep_s, "Try another timestep for the candidate (s)")
      ->check(CLI::Range(1e-4, 0.02));
  fidelity->add_flag("--exact-contacts", fid_args->exact_contacts,
                     "Candidate without sphere proxies");
  fidelity
      ->add_option("--hand", fid_args->hand,
                   "The robot's hand, instead of the scenes' own: " + core::kHandNames.List())
      ->check(CLI::IsMember(core::kHandNames.Names()));
  fidelity->callback([fid_args, &exit_code] { exit_code = RunFidelity(*fid_args); });
}

}  // namespace gf::cli

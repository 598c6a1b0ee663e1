// guidefleet plan: one robot, one scene, Guided-RTC with a chosen guidance source and planner.
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <unistd.h>

#include <cli/commands.h>
#include <cli/run_options.h>
#include <sim/builtin_scenes.h>
#include <sim/scene_render.h>
#include <worker/grtc/run_result_json.h>
#include <worker/guidance/guidance_factory.h>

namespace gf::cli {
namespace {

// Live progress on stderr: events as lines; while a call plans, one status line rewritten in place
// on a terminal, or a line every 10 s otherwise.
class ConsoleProgress : public worker::grtc::ProgressObserver {
 public:
  ConsoleProgress() : tty_(::isatty(STDERR_FILENO) != 0) {}
  void OnProgress(const worker::grtc::Progress& p) override {
    const std::string line =
        fmt::format("[{:7.1f} / {:.0f} s] {}: {}", p.used_s, p.budget_s, p.phase, p.message);
    if (p.message == "planning") {
      if (tty_) {
        fmt::print(stderr, "\r{}\033[K", line);
        pending_ = true;
      } else if (p.used_s >= next_tick_) {
        fmt::print(stderr, "{}\n", line);
        next_tick_ = p.used_s + 10.0;
      }
      return;
    }
    if (pending_) fmt::print(stderr, "\r\033[K");
    pending_ = false;
    fmt::print(stderr, "{}\n", line);
  }

 private:
  bool tty_;
  bool pending_ = false;
  double next_tick_ = 0.0;
};

struct PlanArgs {
  std::string scene;
  std::string guidance = "synthetic";
  RunOptions run;
  bool json = false;
  std::string svg;
};

void PrintSummary(const worker::grtc::RunResult& r, const core::Scene& scene) {
  fmt::print(
      "{}: {} after {:.1f} s of {:.0f} s ({} clock); guidance {:.1f} s; {} actions proposed, {} "
      "succeeded\n",
      r.scene,
      r.success ? "SUCCESS"
                : "FAILURE (" + std::string(worker::grtc::RunFailureName(r.failure)) + ")",
      r.planning_time_s, r.time_limit_s, core::kBudgetClockNames.Name(r.clock), r.guidance_time_s,
      r.actions_proposed, r.actions_succeeded);
  if (!r.failure_detail.empty()) fmt::print("  {}\n", r.failure_detail);
  int n = 0;
  for (const auto& a : r.actions) {
    if (a.action.is_reach()) {
      fmt::print("  {:2}. reach                          {:<17} decision {:4.1f} s  {}\n", ++n,
                 r.reach_status, a.decision_time_s, a.note);
      continue;
    }
    const std::string what = fmt::format(
        "push {} -> ({:.3f}, {:.3f})",
        a.action.object < scene.objects.size() ? scene.objects[a.action.object].name : "?",
        a.action.target.x(), a.action.target.y());
    fmt::print("  {:2}. {:<30} {:<17} decision {:4.1f} s, planning {:5.1f} s  {}\n", ++n, what,
               a.outcome ? core::ActionOutcomeName(*a.outcome) : "", a.decision_time_s,
               a.planning_time_s, a.note);
  }
  fmt::print(
      "  phases: guidance {:.1f} s, approach {:.1f} s, push {:.1f} s, reach {:.1f} s; wall time "
      "{:.1f} s; seed {}\n",
      r.phases.guidance_s, r.phases.approach_s, r.phases.push_s, r.phases.reach_s, r.wall_time_s,
      r.seed);
  fmt::print("  {} hand, physics {}\n  {}\n", r.hand, r.physics, sim::DescribeCounts(r.counts));
}

int RunPlan(const PlanArgs& args) {
  const core::Result<core::Scene> loaded = sim::LoadSceneSpec(args.scene);
  if (!loaded.ok()) {
    fmt::print(stderr, "{}\n", loaded.message());
    return 2;
  }
  const core::Scene scene = args.run.WithHand(*loaded);
  auto source = worker::guidance::MakeGuidance(args.guidance, scene, args.run.seed);
  if (!source.ok()) {
    fmt::print(stderr, "guidefleet plan: --guidance: {}\n", source.message());
    return 2;
  }
  auto model = sim::WorldModel::Create(scene, args.run.Physics());
  if (!model.ok()) {
    fmt::print(stderr, "guidefleet plan: {}\n", model.message());
    return 1;
  }
  const worker::grtc::GrtcOptions options = args.run.ToGrtc(args.run.planner, args.run.seed);
  ConsoleProgress progress;
  fmt::print(stderr,
             "{}: Guided-RTC with {} guidance and {}, T_overall {:.0f} s, T_pushing {:.0f} s ({} "
             "clock), seed {}; {} hand, physics {}\n",
             scene.name, (*source)->Name(), args.run.planner, options.time_limit_s,
             options.push_time_limit_s, core::kBudgetClockNames.Name(options.clock), options.seed,
             core::kHandNames.Name(scene.hand), (*model)->settings().Describe());
  const worker::grtc::RunResult result =
      worker::grtc::RunGrtc(**model, **source, options, &progress);
  if (args.json) {
    fmt::print("{}\n", worker::grtc::RunResultJson(result, scene));
  } else {
    PrintSummary(result, scene);
  }
  if (!args.svg.empty()) {
    sim::RenderOptions picture;
    picture.title = fmt::format("{}: {} + {}, {}", scene.name, result.guidance, result.planner,
                                result.success ? "success" : "failure");
    for (const auto& o : scene.objects) picture.before_poses.push_back(o.pose);
    picture.object_poses = result.final_objects;
    picture.robot = result.final_robot;
    picture.robot_path = result.robot_path;
    if (const core::Status written = sim::WriteSceneImage(scene, picture, args.svg);
        !written.ok()) {
      fmt::print(stderr, "guidefleet plan: {}\n", written.message());
      return 1;
    }
    fmt::print(stderr, "picture: {}\n", args.svg);
  }
  return 0;
}

}  // namespace

void RegisterPlanCommand(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* plan = root.add_subcommand("plan",
                                       "Run one robot on one scene: Guided-RTC with a guidance "
                                       "source and a low-level planner. Exits 0 "
                                       "when the run completed, whatever its outcome");
  plan->add_option("scene", args->scene, "Scene file, or builtin:paper-s1 ... builtin:paper-s10")
      ->required();
  plan->add_option(
          "--guidance", args->guidance,
          std::string("Where high-level actions come from: ") + worker::guidance::kGuidanceNames)
      ->capture_default_str();
  args->run.Register(*plan, /*with_planner=*/true);
  plan->add_flag("--json", args->json, "Print the result record as one JSON object on stdout");
  plan->add_option("--svg", args->svg, "Draw the scene with the executed path (.svg or .png)");
  plan->callback([args, &exit_code] { exit_code = RunPlan(*args); });
}

}  // namespace gf::cli

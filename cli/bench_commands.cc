// guidefleet bench planners: the paper's benchmark - every (scene, run, guidance+planner) - with a
// progress bar, then the comparison of Fig. 6 and Table I.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cli/commands.h>
#include <cli/run_options.h>
#include <core/clock.h>
#include <core/statistics.h>
#include <sim/builtin_scenes.h>
#include <sim/scene_files.h>
#include <sim/world.h>
#include <worker/guidance/guidance_factory.h>

namespace gf::cli {
namespace {

namespace fs = std::filesystem;

struct Config {
  std::string guidance;
  std::string planner;
  std::optional<double> reach_first_s;  // "+reach-first=S"; none: --reach-first's
  std::string label() const {
    return guidance + "+" + planner +
           (reach_first_s ? fmt::format("+reach-first={:g}", *reach_first_s) : "");
  }
};

struct Job {
  size_t scene;
  int run;
  size_t config;
};

struct BenchArgs {
  std::string scenes = "builtin";
  int runs = 2;
  std::string planners = "none+rrt,none+kpiece,heuristic+rrt,synthetic+rrt";
  int jobs = 2;
  std::string csv;
  RunOptions run;
};

constexpr std::string_view kReachFirstPrefix = "reach-first=";

// GUIDANCE+PLANNER[+reach-first=S], e.g. synthetic+rrt or synthetic+rrt+reach-first=10.
core::Result<Config> ParseConfig(const std::string& item) {
  const size_t plus = item.find('+');
  if (plus == std::string::npos) {
    return core::Status::Error("--planners: '" + item +
                               "' is not GUIDANCE+PLANNER (e.g. synthetic+rrt)");
  }
  const size_t second = item.find('+', plus + 1);
  Config c{item.substr(0, plus), item.substr(plus + 1, second - plus - 1), std::nullopt};
  if (!worker::planning::ParsePlanner(c.planner)) {
    return core::Status::Error("--planners: unknown planner '" + c.planner + "' in '" + item +
                               "'; use rrt or kpiece");
  }
  if (second != std::string::npos) {
    const std::string option = item.substr(second + 1);
    char* end = nullptr;
    const std::string value =
        option.starts_with(kReachFirstPrefix) ? option.substr(kReachFirstPrefix.size()) : "";
    const double seconds = std::strtod(value.c_str(), &end);
    if (value.empty() || end != value.c_str() + value.size() || !(seconds >= 0.0) ||
        !std::isfinite(seconds)) {
      return core::Status::Error("--planners: '" + option + "' in '" + item +
                                 "' is not reach-first=SECONDS (0 or more)");
    }
    c.reach_first_s = seconds;
  }
  return c;
}

core::Result<std::vector<Config>> ParseConfigs(const std::string& list) {
  std::vector<Config> configs;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t end = std::min(list.find(',', start), list.size());
    auto config = ParseConfig(list.substr(start, end - start));
    if (!config.ok()) return config.status();
    configs.push_back(std::move(config).value());
    start = end + 1;
  }
  return configs;
}

// The scenes of `where` (a directory of scene files, or a built-in set: builtin is the paper's),
// with --hand's hand if given. A directory wins over a set of the same name.
core::Result<std::vector<core::Scene>> LoadScenes(const std::string& where,
                                                  const RunOptions& hand) {
  std::vector<std::string> specs;
  std::error_code ec;
  if (fs::is_directory(where, ec)) {
    auto files = sim::SceneFilesIn(where);
    if (!files.ok()) return core::Status::Error("--scenes: " + files.message());
    specs = std::move(files).value();
  } else {
    specs = sim::BuiltinSceneSpecs(where == "builtin" ? "paper" : where);
    if (specs.empty()) {
      return core::Status::Error(fmt::format(
          "--scenes: {} is neither a directory nor a built-in set ({}; builtin is paper)", where,
          fmt::join(sim::BuiltinSceneSets(), ", ")));
    }
  }
  std::vector<core::Scene> scenes;
  for (const std::string& spec : specs) {
    auto scene = sim::LoadSceneSpec(spec);
    if (!scene.ok()) return scene.status();
    scenes.push_back(hand.WithHand(std::move(scene).value()));
  }
  return scenes;
}

std::string MeanSd(const std::vector<double>& v, int precision = 1) {
  return fmt::format("{:.{}f} ({:.{}f})", core::Mean(v), precision, core::SampleStdDev(v),
                     precision);
}

void PrintTables(const std::vector<core::Scene>& scenes, const std::vector<Config>& configs,
                 const std::vector<Job>& jobs,
                 const std::vector<worker::grtc::RunResult>& results) {
  fmt::print("\nOverall (Fig. 6, Table I)\n");
  fmt::print("{:<16} {:>5} {:>22} {:>18} {:>16} {:>16} {:>16}\n", "guidance+planner", "runs",
             "success [95% CI]", "planning s (sd)", "proposed (sd)", "successful (sd)",
             "guidance s (sd)");
  for (size_t c = 0; c < configs.size(); ++c) {
    int runs = 0, successes = 0;
    std::vector<double> time, proposed, succeeded, guidance;
    for (size_t j = 0; j < jobs.size(); ++j) {
      if (jobs[j].config != c) continue;
      const auto& r = results[j];
      ++runs;
      successes += r.success;
      time.push_back(r.planning_time_s);
      proposed.push_back(r.actions_proposed);
      succeeded.push_back(r.actions_succeeded);
      guidance.push_back(r.guidance_time_s);
    }
    const core::Interval ci = core::WilsonInterval(successes, runs);
    fmt::print("{:<16} {:>5} {:>8.0f}% [{:3.0f}%, {:3.0f}%] {:>18} {:>16} {:>16} {:>16}\n",
               configs[c].label(), runs, 100.0 * successes / std::max(1, runs), 100.0 * ci.low,
               100.0 * ci.high, MeanSd(time), MeanSd(proposed), MeanSd(succeeded),
               MeanSd(guidance));
  }
  fmt::print("\nPer scene: successes/runs, mean planning time (s)\n{:<12}", "scene");
  for (const Config& c : configs) fmt::print(" {:>18}", c.label());
  fmt::print("\n");
  for (size_t s = 0; s < scenes.size(); ++s) {
    fmt::print("{:<12}", scenes[s].name);
    for (size_t c = 0; c < configs.size(); ++c) {
      int runs = 0, ok = 0;
      std::vector<double> time;
      for (size_t j = 0; j < jobs.size(); ++j) {
        if (jobs[j].scene != s || jobs[j].config != c) continue;
        ++runs;
        ok += results[j].success;
        time.push_back(results[j].planning_time_s);
      }
      fmt::print(" {:>10} {:>7.1f}", fmt::format("{}/{}", ok, runs), core::Mean(time));
    }
    fmt::print("\n");
  }
  // How much each configuration searched and which rules its searches ran into.
  fmt::print("\nPropagations per run and the share each validity rule rejected\n");
  fmt::print("{:<16} {:>14}", "guidance+planner", "propagations");
  for (const auto& [violation, name] : sim::kViolationNames.entries()) {
    if (violation != sim::Violation::kNone) fmt::print(" {:>20}", name);
  }
  fmt::print("\n");
  for (size_t c = 0; c < configs.size(); ++c) {
    sim::PropagationCounts total;
    std::vector<double> per_run;
    for (size_t j = 0; j < jobs.size(); ++j) {
      if (jobs[j].config != c) continue;
      total += results[j].counts;
      per_run.push_back(static_cast<double>(results[j].counts.propagations));
    }
    fmt::print("{:<16} {:>14}", configs[c].label(), MeanSd(per_run, 0));
    for (const auto& [violation, name] : sim::kViolationNames.entries()) {
      if (violation == sim::Violation::kNone) continue;
      fmt::print(" {:>19.1f}%", 100.0 * static_cast<double>(total.Rejected(violation)) /
                                    static_cast<double>(std::max<uint64_t>(1, total.propagations)));
    }
    fmt::print("\n");
  }
  // How runs failed, per configuration.
  fmt::print("\nFailures by kind\n");
  for (size_t c = 0; c < configs.size(); ++c) {
    std::map<std::string, int> kinds;
    std::map<std::string, int> namo;
    for (size_t j = 0; j < jobs.size(); ++j) {
      if (jobs[j].config != c || results[j].success) continue;
      ++kinds[std::string(worker::grtc::RunFailureName(results[j].failure))];
      for (const auto& a : results[j].actions) {
        if (a.note.starts_with("NAMO failed: ")) ++namo[a.note.substr(0, a.note.find(" outside"))];
      }
    }
    std::string line;
    for (const auto& [kind, n] : kinds) line += fmt::format("{} {}  ", kind, n);
    fmt::print("{:<16} {}\n", configs[c].label(), line.empty() ? "none" : line);
    for (const auto& [why, n] : namo) fmt::print("{:<16}   {} x {}\n", "", n, why);
  }
}

void WriteCsv(const std::string& path, const std::vector<core::Scene>& scenes,
              const std::vector<Config>& configs, const std::vector<Job>& jobs,
              const std::vector<worker::grtc::RunResult>& results) {
  std::ofstream out(path);
  out << "scene,hand,physics,guidance,planner,run,seed,budget_clock,time_limit_s,success,failure,"
         "planning_time_s,guidance_time_s,approach_s,push_s,reach_s,actions_proposed,actions_"
         "succeeded,reach_status,wall_time_s,propagations,reach_first_s,solved_first";
  for (const auto& [violation, name] : sim::kViolationNames.entries()) {
    if (violation != sim::Violation::kNone) out << ",rejected_" << name;
  }
  out << "\n";
  for (size_t j = 0; j < jobs.size(); ++j) {
    const auto& r = results[j];
    out << fmt::format(
        "{},{},\"{}\",{},{},{},{},{},{},{},{},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{},{},{},{:.3f},{"
        "}",
        scenes[jobs[j].scene].name, r.hand, r.physics, configs[jobs[j].config].guidance,
        configs[jobs[j].config].planner, jobs[j].run, r.seed, core::kBudgetClockNames.Name(r.clock),
        r.time_limit_s, r.success ? 1 : 0,
        r.success ? "" : std::string(worker::grtc::RunFailureName(r.failure)), r.planning_time_s,
        r.guidance_time_s, r.phases.approach_s, r.phases.push_s, r.phases.reach_s,
        r.actions_proposed, r.actions_succeeded, r.reach_status, r.wall_time_s,
        r.counts.propagations);
    out << fmt::format(",{:g},{}", r.reach_first_s, r.solved_first ? 1 : 0);
    for (const auto& [violation, name] : sim::kViolationNames.entries()) {
      if (violation != sim::Violation::kNone) out << ',' << r.counts.Rejected(violation);
    }
    out << '\n';
  }
}

int RunBench(const BenchArgs& args) {
  auto configs = ParseConfigs(args.planners);
  if (!configs.ok()) {
    fmt::print(stderr, "guidefleet bench planners: {}\n", configs.message());
    return 2;
  }
  auto scenes = LoadScenes(args.scenes, args.run);
  if (!scenes.ok()) {
    fmt::print(stderr, "guidefleet bench planners: {}\n", scenes.message());
    return 2;
  }
  for (const Config& c : *configs) {
    if (auto probe = worker::guidance::MakeGuidance(c.guidance, scenes->front(), 1); !probe.ok()) {
      fmt::print(stderr, "guidefleet bench planners: --planners: {}\n", probe.message());
      return 2;
    }
  }
  std::vector<Job> jobs;
  for (size_t s = 0; s < scenes->size(); ++s) {
    for (int run = 0; run < args.runs; ++run) {
      for (size_t c = 0; c < configs->size(); ++c) jobs.push_back({s, run, c});
    }
  }
  fmt::print(stderr,
             "{} runs: {} scenes x {} runs x {} configurations, T_overall {:.0f} s on the {} "
             "clock, {} jobs at once; {} hand, physics {}\n",
             jobs.size(), scenes->size(), args.runs, configs->size(), args.run.time_limit_s,
             args.run.budget_clock, args.jobs,
             args.run.hand.empty() ? "the scenes'" : args.run.hand, args.run.Physics().Describe());
  std::vector<worker::grtc::RunResult> results(jobs.size());
  std::atomic<size_t> next{0};
  std::atomic<size_t> done{0};
  std::mutex print;
  const double started = core::WallSeconds();
  auto worker_loop = [&] {
    for (size_t j = next++; j < jobs.size(); j = next++) {
      const Job& job = jobs[j];
      const core::Scene& scene = (*scenes)[job.scene];
      const Config& config = (*configs)[job.config];
      const uint64_t seed = args.run.seed + static_cast<uint64_t>(job.run);
      auto source = worker::guidance::MakeGuidance(config.guidance, scene, seed);
      auto model = sim::WorldModel::Create(scene, args.run.Physics());
      worker::grtc::GrtcOptions options = args.run.ToGrtc(config.planner, seed);
      if (config.reach_first_s) options.reach_first_s = *config.reach_first_s;
      results[j] = worker::grtc::RunGrtc(**model, **source, options);
      const size_t finished = ++done;
      const double elapsed = core::WallSeconds() - started;
      const double left =
          elapsed / static_cast<double>(finished) * static_cast<double>(jobs.size() - finished);
      const std::lock_guard<std::mutex> lock(print);
      const int width = 30;
      const int filled = static_cast<int>(width * finished / jobs.size());
      fmt::print(stderr,
                 "[{}{}] {}/{} runs, {:.1f} min, ~{:.1f} min left; {} {} run {}: {} in {:.1f} s\n",
                 std::string(static_cast<size_t>(filled), '#'),
                 std::string(static_cast<size_t>(width - filled), '.'), finished, jobs.size(),
                 elapsed / 60.0, left / 60.0, scene.name, config.label(), job.run,
                 results[j].success ? "success"
                                    : std::string(worker::grtc::RunFailureName(results[j].failure)),
                 results[j].planning_time_s);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, args.jobs); ++t) pool.emplace_back(worker_loop);
  for (std::thread& t : pool) t.join();
  PrintTables(*scenes, *configs, jobs, results);
  if (!args.csv.empty()) {
    WriteCsv(args.csv, *scenes, *configs, jobs, results);
    fmt::print(stderr, "wrote {}\n", args.csv);
  }
  return 0;
}

}  // namespace

void RegisterBenchCommands(CLI::App& root, int& exit_code) {
  CLI::App* bench = root.add_subcommand("bench", "Benchmarks that run many planning problems");
  bench->require_subcommand(1);
  auto args = std::make_shared<BenchArgs>();
  CLI::App* planners =
      bench->add_subcommand("planners",
                            "The paper's planner comparison: every (scene, run, guidance+planner), "
                            "then success rates with "
                            "95% intervals, planning times and actions (Fig. 6, Table I)");
  planners
      ->add_option("--scenes", args->scenes,
                   "A directory of scene files, or a built-in set: paper (or builtin; the ten "
                   "paper scenes), hard (twenty cluttered scenes, scenes/hard/)")
      ->capture_default_str();
  planners
      ->add_option("--runs", args->runs,
                   "Runs per scene and configuration (run r uses seed --seed + r)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  planners
      ->add_option("--planners", args->planners,
                   "Comma-separated GUIDANCE+PLANNER configurations, each with an optional "
                   "+reach-first=SECONDS of its own (e.g. synthetic+rrt+reach-first=10)")
      ->capture_default_str();
  planners->add_option("--jobs", args->jobs, "Runs at once (threads)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  planners->add_option("--csv", args->csv, "Write one row per run to this file");
  args->run.Register(*planners, /*with_planner=*/false);
  planners->callback([args, &exit_code] { exit_code = RunBench(*args); });
}

}  // namespace gf::cli

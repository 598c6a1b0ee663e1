// guidefleet worker | run: the fleet over DDS.
#include <atomic>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <fmt/format.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <analytics/recorder.h>
#include <cli/commands.h>
#include <core/statistics.h>
#include <orchestrator/automatic_operator.h>
#include <orchestrator/experiment_runner.h>
#include <orchestrator/local_workers.h>
#include <worker/guidance/observation_json.h>
#include <worker/guidance/synthetic_operator.h>
#include <worker/node/worker_node.h>

namespace gf::cli {
namespace {

std::atomic<bool> g_stop{false};

void OnSignal(int) { g_stop = true; }

void CatchStopSignals() {
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

struct DdsArgs {
  uint32_t domain = 0;
  std::string config;
  void Register(CLI::App& app) {
    app.add_option("--domain", domain, "DDS domain id")
        ->check(CLI::Range(0, 200))
        ->capture_default_str();
    app.add_option(
           "--dds-config", config,
           "Cyclone DDS configuration file for a fleet across machines (default: loopback only)")
        ->check(CLI::ExistingFile);
  }
  idl::DdsOptions Options() const { return {domain, config}; }
};

struct WorkerArgs {
  std::string robot_id;
  std::string backend = "sim";
  DdsArgs dds;
  int64_t parent_pid = 0;
};

int RunWorker(const WorkerArgs& args) {
  if (args.parent_pid != 0) {
    // Started by an orchestrator: go when it goes, even if it is killed.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != args.parent_pid) return 0;
  }
  CatchStopSignals();
  worker::node::WorkerOptions options;
  options.robot_id = args.robot_id;
  options.backend = args.backend;
  options.dds = args.dds.Options();
  auto node = worker::node::WorkerNode::Create(options);
  if (!node.ok()) {
    fmt::print(stderr, "guidefleet worker: {}\n", node.message());
    return 1;
  }
  spdlog::info("worker {} ready on DDS domain {}", args.robot_id, args.dds.domain);
  (*node)->Run(g_stop);
  return 0;
}

// The synthetic operator as an automatic operator: one SyntheticOperator per robot (its memory of
// failed pushes is per robot), seeded from the experiment.
orchestrator::DecideFn SyntheticDecide(uint64_t seed) {
  auto operators = std::make_shared<
      std::map<std::string, std::unique_ptr<worker::guidance::SyntheticOperator>>>();
  return [operators,
          seed](const operator_queue::Request& r) -> core::Result<orchestrator::AutomaticDecision> {
    auto parsed = worker::guidance::ObservationFromJson(r.observation_json);
    if (!parsed.ok()) return parsed.status();
    auto& op = (*operators)[r.robot_id];
    if (!op)
      op = std::make_unique<worker::guidance::SyntheticOperator>(
          seed + std::hash<std::string>{}(r.robot_id));
    const worker::guidance::Decision d = op->Next(parsed->observation);
    orchestrator::AutomaticDecision out;
    out.think_s = d.extra_time_s;
    out.answer.reach = d.action.is_reach();
    if (!out.answer.reach) {
      out.answer.object = parsed->scene->objects[d.action.object].name;
      out.answer.x = d.action.target.x();
      out.answer.y = d.action.target.y();
    }
    return out;
  };
}

struct RunArgs {
  std::string experiment;
  std::string db = "guidefleet.db";
  int robots = 0;
  std::string workers = "local";
  bool resume = false;
  DdsArgs dds;
  std::string log_level = "warn";
};

void PrintSummary(analytics::Database& db, int64_t experiment_id) {
  auto summary = orchestrator::Summarize(db, experiment_id);
  if (!summary.ok()) {
    fmt::print(stderr, "{}\n", summary.message());
    return;
  }
  auto ms = [](const std::vector<double>& v) {
    return fmt::format("{:.1f} ({:.1f})", core::Mean(v), core::SampleStdDev(v));
  };
  fmt::print("\n{:<14} {:>5} {:>9} {:>18} {:>22} {:>20}\n", "condition", "runs", "success",
             "guidance s (sd)", "overall planning s (sd)", "planner idle s (sd)");
  for (const auto& c : *summary) {
    fmt::print("{:<14} {:>5} {:>8.0f}% {:>18} {:>22} {:>20}\n", c.condition, c.runs,
               100.0 * c.successes / std::max(1, c.runs), ms(c.guidance_s), ms(c.planning_s),
               ms(c.idle_s));
  }
}

int RunExperiment(const RunArgs& args) {
  auto experiment = args.experiment.empty()
                        ? core::Result<orchestrator::Experiment>(orchestrator::DefaultExperiment())
                        : orchestrator::LoadExperiment(args.experiment);
  if (!experiment.ok()) {
    fmt::print(stderr, "{}\n", experiment.message());
    return 2;
  }
  if (experiment->operator_kind == "human") {
    fmt::print(stderr,
               "guidefleet run: a human operator needs the queue terminal, which is not built yet; "
               "use [operator] "
               "kind = \"synthetic\"\n");
    return 2;
  }
  CatchStopSignals();
  auto recorder = analytics::Recorder::Open(args.db);
  if (!recorder.ok()) {
    fmt::print(stderr, "{}\n", recorder.message());
    return 1;
  }
  auto ledger = orchestrator::Ledger::Open(args.db);
  if (!ledger.ok()) {
    fmt::print(stderr, "{}\n", ledger.message());
    return 1;
  }
  auto fleet = orchestrator::Fleet::Create(args.dds.Options(), **recorder);
  if (!fleet.ok()) {
    fmt::print(stderr, "{}\n", fleet.message());
    return 1;
  }
  int robots = args.robots;
  for (const auto& c : experiment->conditions) robots = std::max(robots, c.robots);
  std::optional<orchestrator::LocalWorkers> local;
  if (args.workers == "local") {
    auto started = orchestrator::LocalWorkers::Start(robots, args.dds.Options(), args.log_level);
    if (!started.ok()) {
      fmt::print(stderr, "{}\n", started.message());
      return 1;
    }
    local.emplace(std::move(started).value());
  }
  fmt::print(stderr, "{}: waiting for {} workers on DDS domain {}...\n", experiment->name, robots,
             args.dds.domain);
  if (!(*fleet)->WaitForWorkers(robots, args.workers == "local" ? 30.0 : 600.0)) {
    fmt::print(stderr, "guidefleet run: only {} of {} workers joined\n",
               (*fleet)->IdleWorkers().size(), robots);
    return 1;
  }
  orchestrator::AutomaticOperator synthetic(**fleet, "synthetic", SyntheticDecide(experiment->seed),
                                            experiment->operator_switching_cost_s);
  std::mutex print;
  orchestrator::ExperimentRunner runner(**fleet, **ledger, [&](const std::string& line) {
    const std::lock_guard<std::mutex> lock(print);
    fmt::print(stderr, "{}\n", line);
  });
  auto report = runner.Run(*experiment, args.resume, g_stop);
  (*fleet)->BeginShutdown();
  if (!report.ok()) {
    fmt::print(stderr, "guidefleet run: {}\n", report.message());
    return 1;
  }
  (*recorder)->Flush();
  fmt::print("{}: {} of {} jobs done in {:.0f} s ({} interrupted){}; recorded to {}\n",
             experiment->name, report->done, report->jobs, report->wall_s, report->interrupted,
             report->stopped ? ", stopped" : "", args.db);
  fmt::print("operator: {} answers, busy {:.1f} s of {:.1f} s\n", synthetic.answered(),
             synthetic.busy_s(), report->wall_s);
  PrintSummary((*ledger)->db(), report->experiment_id);
  return report->stopped ? 130 : 0;
}

}  // namespace

void RegisterFleetCommands(CLI::App& root, int& exit_code) {
  auto worker_args = std::make_shared<WorkerArgs>();
  CLI::App* worker = root.add_subcommand(
      "worker", "One robot worker: joins the DDS domain, takes jobs, runs Guided-RTC");
  worker->add_option("--robot-id", worker_args->robot_id, "This robot's id")->required();
  worker->add_option("--backend", worker_args->backend, "Robot backend")
      ->check(CLI::IsMember({"sim"}))
      ->capture_default_str();
  worker_args->dds.Register(*worker);
  worker
      ->add_option("--parent-pid", worker_args->parent_pid,
                   "Exit when this process (the orchestrator) exits")
      ->group("");
  worker->callback([worker_args, &exit_code] { exit_code = RunWorker(*worker_args); });

  auto run_args = std::make_shared<RunArgs>();
  CLI::App* run = root.add_subcommand("run",
                                      "Run an experiment on the fleet (default: the built-in one: "
                                      "4 robots on 4 paper scenes, guided in "
                                      "parallel by the synthetic operator), recording to SQLite");
  run->add_option("experiment", run_args->experiment, "Experiment file (TOML; docs/experiments.md)")
      ->check(CLI::ExistingFile);
  run->add_option("--db", run_args->db, "SQLite database to record to")->capture_default_str();
  run->add_option("--robots", run_args->robots,
                  "Workers to start (at least the largest condition's robots)");
  run->add_option("--workers", run_args->workers,
                  "local: start worker processes here; external: wait for workers")
      ->check(CLI::IsMember({"local", "external"}))
      ->capture_default_str();
  run->add_flag("--resume", run_args->resume,
                "Finish the newest unfinished run of this experiment in --db");
  run->add_option("--worker-log-level", run_args->log_level, "Log level of the local workers")
      ->capture_default_str();
  run_args->dds.Register(*run);
  run->callback([run_args, &exit_code] { exit_code = RunExperiment(*run_args); });
}

}  // namespace gf::cli

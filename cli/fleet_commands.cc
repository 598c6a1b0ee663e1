// guidefleet run | serve | submit: the fleet over DDS.
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <analytics/recorder.h>
#include <analytics/sqlite_fleet_log.h>
#include <cli/allocator_restart.h>
#include <cli/commands.h>
#include <cli/dds_args.h>
#include <cli/positive.h>
#include <cli/report_source.h>
#include <cli/stop_signal.h>
#include <cli/terminal_launch.h>
#include <core/clock.h>
#include <core/heap_usage.h>
#include <core/statistics.h>
#include <hardware/ros_access.h>
#include <operator_queue/policy.h>
#include <orchestrator/automatic_operator.h>
#include <orchestrator/experiment_runner.h>
#include <orchestrator/jobs_file.h>
#include <orchestrator/local_workers.h>
#include <orchestrator/scale_model.h>
#include <orchestrator/service.h>
#include <reports/report_html.h>
#include <reports/report_json.h>
#include <sim/builtin_scenes.h>
#include <terminal/server.h>
#include <worker/guidance/observation_json.h>
#include <worker/guidance/synthetic_operator.h>

namespace gf::cli {
namespace {

// Local workers share this machine's loopback DDS configuration (idl::LoopbackConfigXml); workers
// elsewhere are bounded by what one orchestrator's bus tells apart (4096 senders) and more.
constexpr int kMaxLocalWorkers = 64;
constexpr int kMaxExternalWorkers = 4000;

// Who answers the robots, how the queue orders them, and where the terminal listens.
struct OperatorArgs {
  std::string kind;    // synthetic | human; empty: the experiment's
  std::string policy;  // empty: the experiment's (fifo)
  TerminalArgs terminal;
  double claim_timeout_s = 60.0;
  std::string experiment;  // the reports at /reports cover this experiment (empty: all)
  int count = 0;           // synthetic operators; 0: the experiment's (1)
  void Register(CLI::App& app, const std::string& kind_help) {
    app.add_option("--operator", kind, kind_help)
        ->check(CLI::IsMember(core::kOperatorKindNames.Names()));
    app.add_option("--policy", policy,
                   "Queue priority policy: " + operator_queue::PolicyNames() +
                       " (switchable at the terminal)")
        ->check([](const std::string& p) {
          return operator_queue::ParsePolicy(p)
                     ? std::string()
                     : "expected one of " + operator_queue::PolicyNames();
        });
    app.add_option("--operators", count,
                   "Synthetic operators sharing the queue (default: the experiment's [operator] "
                   "count, 1)")
        ->check(CLI::Range(1, orchestrator::kMaxSyntheticOperators));
    terminal.Register(app);
    app.add_option("--claim-timeout", claim_timeout_s,
                   "Seconds an operator may hold a request without answering before it goes back "
                   "to the queue")
        ->check(kPositive)
        ->capture_default_str();
  }
};

// The synthetic operator's decisions for automatic operators: one SyntheticOperator per robot
// (its memory of failed pushes is the robot's, whichever operator serves it), seeded from the
// experiment; thread-safe, so several automatic operators can share it.
orchestrator::DecideFn SyntheticDecide(uint64_t seed) {
  struct Shared {
    std::mutex mutex;  // several automatic operators decide at once
    std::map<std::string, std::unique_ptr<worker::guidance::SyntheticOperator>> by_robot;
  };
  auto shared = std::make_shared<Shared>();
  return [shared,
          seed](const operator_queue::Request& r) -> core::Result<orchestrator::AutomaticDecision> {
    auto parsed = worker::guidance::ObservationFromJson(r.observation_json);
    if (!parsed.ok()) return parsed.status();
    const std::lock_guard<std::mutex> lock(shared->mutex);
    auto& op = shared->by_robot[r.robot_id];
    if (!op)
      op = std::make_unique<worker::guidance::SyntheticOperator>(seed +
                                                                 core::StableHash(r.robot_id));
    const worker::guidance::Decision d = op->Next(parsed->observation);
    orchestrator::AutomaticDecision out;
    out.think_s = d.extra_time_s;
    out.answer.reach = d.action.is_reach();
    out.answer.basis = d.basis;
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
  OperatorArgs op;
  std::string db = "guidefleet.db";
  int robots = 0;
  std::string workers = "local";
  bool resume = false;
  int64_t seed = -1;       // >= 0: instead of the file's `seed`
  bool lookahead = false;  // on for every condition
  bool speculate = false;
  bool suggest = false;
  double fallback_after_s = 0.0;
  double reach_first_s = 0.0;  // > 0: every condition's
  std::string execution;       // empty: each condition's
  DdsArgs dds;
  std::string log_level = "warn";
};

void PrintSummary(analytics::JobStore& store, int64_t experiment_id) {
  auto summary = orchestrator::Summarize(store, experiment_id);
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

// Everything an orchestrating command needs: the recorder and ledger on the database, the fleet on
// the DDS domain, the operator terminal, local workers (unless external), the synthetic operator
// (unless a person answers).
struct Session {
  // A scale model's model time (declared first: everything below holds it); null: real time.
  std::unique_ptr<core::ScaledClock> model_clock;
  const core::Clock& clock() const {
    return model_clock ? static_cast<const core::Clock&>(*model_clock) : core::SystemClock();
  }
  std::unique_ptr<analytics::Recorder> recorder;
  std::unique_ptr<analytics::SqliteFleetLog> log;
  std::unique_ptr<orchestrator::Ledger> ledger;
  std::unique_ptr<orchestrator::Fleet> fleet;
  std::unique_ptr<LaunchedTerminal> terminal;
  std::optional<orchestrator::LocalWorkers> local;
  std::vector<std::unique_ptr<orchestrator::AutomaticOperator>> synthetic;
  std::mutex print;

  void Progress(const std::string& line) {
    const std::lock_guard<std::mutex> lock(print);
    fmt::print(stderr, "{}\n", line);
  }

  // What the wire refused during the session, said once at its end (nothing when nothing was).
  ~Session() {
    if (!fleet) return;
    const idl::BusStats bus = fleet->bus_stats();
    std::string parts;
    auto add = [&](const std::string& kind, uint64_t n) {
      if (n > 0) parts += (parts.empty() ? "" : ", ") + fmt::format("{} {}", kind, n);
    };
    add("malformed", bus.malformed);
    add("stale", bus.stale);
    add("implausible", bus.ahead);
    add("not from the robot they name", bus.misattributed);
    for (const auto& [kind, n] : fleet->refusals()) add(kind, n);
    if (!parts.empty()) fmt::print(stderr, "the wire: refused samples ({})\n", parts);
  }
};

// Opens a session, or prints why not and returns the exit code in `exit_code`.
// `op.kind` and `op.policy` must be set.
std::unique_ptr<Session> OpenSession(const std::string& db, const DdsArgs& dds,
                                     const std::string& workers, int robots,
                                     const std::vector<orchestrator::RobotSpec>& specs,
                                     const std::string& log_level, uint64_t seed,
                                     double switching_cost_s, const OperatorArgs& op,
                                     int& exit_code, const orchestrator::ScaleModel& model = {}) {
  auto session = std::make_unique<Session>();
  if (model.time_scale > 1.0) {
    // Every clock of the run slows down together: this process's (the synthetic operator's
    // thinking, the record) and the workers' (--time-scale).
    core::SetWallTimeScale(model.time_scale);
    session->model_clock = std::make_unique<core::ScaledClock>(
        core::SystemClock(), core::UnixTimeNs(), model.time_scale);
  }
  auto fail = [&](const std::string& message) {
    fmt::print(stderr, "{}\n", message);
    exit_code = 1;
    return nullptr;
  };
  auto recorder = analytics::Recorder::Open(db);
  if (!recorder.ok()) return fail(recorder.message());
  session->recorder = std::move(recorder).value();
  auto ledger = orchestrator::Ledger::Open(db, session->clock());
  if (!ledger.ok()) return fail(ledger.message());
  session->ledger = std::move(ledger).value();
  operator_queue::QueueOptions queue;
  queue.policy = *operator_queue::ParsePolicy(op.policy);
  queue.claim_timeout_ns = static_cast<int64_t>(op.claim_timeout_s * 1e9);
  session->log = std::make_unique<analytics::SqliteFleetLog>(*session->recorder);
  if (core::Status s = dds.CheckKeystore("orchestrator"); !s.ok()) return fail(s.message());
  for (int i = 1; workers == "local" && i <= robots; ++i) {
    if (core::Status s = dds.CheckKeystore(orchestrator::LocalRobotId(i)); !s.ok())
      return fail(s.message());
  }
  for (const orchestrator::RobotSpec& spec : specs) {
    if (workers != "local" || spec.backend != "ros2" || !spec.twin) continue;
    if (core::Status s = dds.CheckKeystore(hardware::RobotSideParticipant(spec.ns),
                                           "--robots ... --ros-robots " + spec.id + ":" + spec.ns);
        !s.ok())
      return fail(s.message());
  }
  auto bus = idl::DdsBus::Create(dds.Options("orchestrator"), idl::WireRole::kOrchestrator,
                                 "orchestrator");
  if (!bus.ok()) return fail(bus.message());
  auto fleet = orchestrator::Fleet::Create(std::move(bus).value(), *session->log, session->clock(),
                                           queue, &core::SystemClock());
  if (!fleet.ok()) return fail(fleet.message());
  session->fleet = std::move(fleet).value();
  terminal::TerminalOptions options;
  options.clock = &session->clock();
  options.reports = [db, experiment = op.experiment, clock = &session->clock()](
                        const std::string& format) -> core::Result<std::string> {
    reports::ReportQuery query;
    query.experiment = experiment;
    query.now_ns = clock->NowNs();
    auto report = BuildReportFrom(db, query);
    if (!report.ok()) return report.status();
    return format == "json" ? reports::ReportJson(*report).dump(2) + "\n"
                            : reports::ReportHtml(*report, /*live=*/true);
  };
  // The terminal goes before the recorder and the fleet (Session's order).
  options.health = [recorder = session->recorder.get(), fleet = session->fleet.get()] {
    const analytics::Recorder::Backlog backlog = recorder->TakeBacklog();
    const idl::BusStats wire = fleet->bus_stats();
    const core::HeapUsage heap = core::ReadHeapUsage();
    return nlohmann::json{{"recorder",
                           {{"committed", recorder->committed()},
                            {"failures", recorder->failures()},
                            {"backlog", backlog.now},
                            {"backlog_peak", backlog.peak}}},
                          {"wire",
                           {{"delivered", wire.delivered},
                            {"stale", wire.stale},
                            {"malformed", wire.malformed},
                            {"implausible", wire.ahead},
                            {"misattributed", wire.misattributed},
                            {"handler_errors", wire.handler_errors}}},
                          {"refused", fleet->refusals()},
                          {"dispatcher", {{"events_waiting", fleet->events_waiting()}}},
                          {"heap",
                           {{"allocator", heap.allocator},
                            {"in_use_bytes", heap.in_use_bytes},
                            {"free_held_bytes", heap.free_held_bytes},
                            {"from_system_bytes", heap.from_system_bytes}}}};
  };
  auto terminal = LaunchTerminal(op.terminal, op.kind == "human", std::move(options),
                                 *session->fleet, *session->fleet);
  if (terminal.ok()) {
    session->terminal = std::move(terminal).value();
    fmt::print(stderr, "queue order: {}\n", op.policy);
  } else if (op.kind == "human") {
    return fail(terminal.message() + " (a human operator needs the terminal; try --port)");
  } else {
    fmt::print(stderr, "warning: {}; running without the terminal\n", terminal.message());
  }
  if (workers == "local") {
    auto started = orchestrator::LocalWorkers::Start(robots, specs, dds.Options(), log_level,
                                                     dds.keystore, seed, model);
    if (!started.ok()) return fail(started.message());
    session->local.emplace(std::move(started).value());
  }
  fmt::print(stderr, "waiting for {} workers on DDS domain {}...\n", robots, dds.domain);
  if (!session->fleet->WaitForWorkers(robots, workers == "local" ? 30.0 : 600.0, StopFlag())) {
    if (StopFlag()) {
      fmt::print(stderr, "stopped while waiting for workers\n");
      exit_code = 130;
      return nullptr;
    }
    return fail(
        fmt::format("only {} of {} workers joined", session->fleet->IdleWorkers().size(), robots));
  }
  if (op.kind == "synthetic") {
    // One decision function for all of them: a robot's memory of failed pushes is the robot's,
    // whoever serves it.
    const orchestrator::DecideFn decide = SyntheticDecide(seed);
    for (int i = 1; i <= op.count; ++i) {
      session->synthetic.push_back(std::make_unique<orchestrator::AutomaticOperator>(
          *session->fleet, op.count == 1 ? "synthetic" : "synthetic-" + std::to_string(i), decide,
          switching_cost_s));
    }
  } else {
    fmt::print(stderr, "waiting for a person to answer at the operator terminal\n");
  }
  return session;
}

int RunExperiment(const RunArgs& args) {
  auto experiment = args.experiment.empty()
                        ? core::Result<orchestrator::Experiment>(orchestrator::DefaultExperiment())
                        : orchestrator::LoadExperiment(args.experiment);
  if (!experiment.ok()) {
    fmt::print(stderr, "{}\n", experiment.message());
    return 2;
  }
  if (args.seed >= 0) {
    if (args.resume) {
      fmt::print(stderr,
                 "guidefleet run: --resume goes on with the seeds the run began with; drop "
                 "--seed\n");
      return 2;
    }
    experiment->seed = static_cast<uint64_t>(args.seed);
  }
  if (!args.op.kind.empty())
    experiment->operator_kind = *core::kOperatorKindNames.Parse(args.op.kind);
  if (!args.op.policy.empty()) experiment->policy = args.op.policy;
  OperatorArgs op = args.op;
  op.kind = std::string(core::kOperatorKindNames.Name(experiment->operator_kind));
  op.policy = experiment->policy;
  op.experiment = experiment->name;
  if (op.count == 0) op.count = experiment->operator_count;
  for (orchestrator::Condition& c : experiment->conditions) {
    if (args.fallback_after_s > 0.0 && !(c.suggest || args.suggest)) {
      fmt::print(stderr,
                 "guidefleet run: --fallback-after needs suggestions: condition {} has no "
                 "`suggest`; add --suggest\n",
                 c.name);
      return 2;
    }
    c.lookahead = c.lookahead || args.lookahead;
    c.speculate = c.speculate || args.speculate;
    c.suggest = c.suggest || args.suggest;
    if (args.fallback_after_s > 0.0) c.fallback_after_s = args.fallback_after_s;
    if (args.reach_first_s > 0.0) c.reach_first_s = args.reach_first_s;
    if (!args.execution.empty()) c.execution = *core::kExecutionPaceNames.Parse(args.execution);
  }
  CatchStopSignals();
  int robots = args.robots;
  for (const auto& c : experiment->conditions) robots = std::max(robots, c.robots);
  orchestrator::ScaleModel model;
  if (experiment->robot_cores > 0.0) {
    if (args.workers != "local") {
      fmt::print(stderr,
                 "guidefleet run: a scale model (robot_cores) holds local workers to their share "
                 "of this machine; drop --workers {}\n",
                 args.workers);
      return 2;
    }
    const int cores = static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
    auto planned = orchestrator::PlanScaleModel(experiment->robot_cores, robots, cores);
    if (!planned.ok()) {
      fmt::print(stderr, "guidefleet run: {}\n", planned.message());
      return 2;
    }
    model = *planned;
    fmt::print(stderr,
               "scale model: {} robots with {:g} {} each on {} cores here: each worker is held to "
               "{:g} cores and every clock of the run goes {:g} times slower than real time; the "
               "times below and in the record are the modelled fleet's\n",
               robots, model.robot_cores, model.robot_cores == 1.0 ? "core" : "cores", cores,
               model.share_cores, model.time_scale);
  }
  int exit_code = 0;
  fmt::print(stderr, "{}: {} conditions from {}\n", experiment->name, experiment->conditions.size(),
             experiment->source);
  auto session =
      OpenSession(args.db, args.dds, args.workers, robots, experiment->robots, args.log_level,
                  experiment->seed, experiment->operator_switching_cost_s, op, exit_code, model);
  if (!session) return exit_code;
  orchestrator::ExperimentRunner runner(*session->fleet, *session->ledger,
                                        [&](const std::string& line) { session->Progress(line); });
  auto report = runner.Run(*experiment, args.resume, StopFlag());
  session->fleet->BeginShutdown();
  if (!report.ok()) {
    fmt::print(stderr, "guidefleet run: {}\n", report.message());
    return 1;
  }
  session->recorder->Flush();
  fmt::print("{}: {} of {} jobs done in {:.0f} s ({} interrupted){}; recorded to {}\n",
             experiment->name, report->done, report->jobs, report->wall_s, report->interrupted,
             report->stopped ? ", stopped" : "", args.db);
  if (model.time_scale > 1.0) {
    fmt::print("scale model: {:.0f} s of the modelled fleet took {:.0f} s of real time here\n",
               report->wall_s, report->wall_s * model.time_scale);
  }
  for (const auto& o : session->synthetic) {
    fmt::print("operator {}: {} answers, busy {:.1f} s of {:.1f} s", o->id(), o->answered(),
               o->busy_s(), report->wall_s);
    if (o->given_back() > 0) {
      fmt::print(" ({} look-aheads given back to serve a robot that waited, after {:.1f} s)",
                 o->given_back(), o->given_back_s());
    }
    fmt::print("\n");
  }
  PrintSummary(session->ledger->store(), report->experiment_id);
  fmt::print("\nmore: guidefleet report {} --experiment {} [--format html --out report.html]\n",
             args.db, experiment->name);
  return report->stopped ? 130 : 0;
}

struct ServeArgs {
  OperatorArgs op;
  orchestrator::ServedJobOptions overlap;
  std::string execution;  // empty: as submitted
  int robots = 4;
  std::string workers = "local";
  std::string db = "guidefleet.db";
  DdsArgs dds;
  std::string log_level = "warn";
  std::string allocator = "auto";  // cli/allocator_restart.h
};

int RunServe(const ServeArgs& args, char** argv) {
  // Before any thread starts (the restart replaces the process).
  if (auto restart = RestartOnJemallocIfChosen(*kAllocatorChoiceNames.Parse(args.allocator), argv);
      !restart.ok()) {
    fmt::print(stderr, "guidefleet serve: {}\n", restart.message());
    return 2;
  }
  CatchStopSignals();
  int exit_code = 0;
  OperatorArgs op = args.op;
  if (op.kind.empty()) op.kind = "human";
  if (op.policy.empty()) op.policy = "fifo";
  if (op.count == 0) op.count = 1;
  if (args.workers == "local" && args.robots > kMaxLocalWorkers) {
    fmt::print(stderr,
               "guidefleet serve: at most {} local workers on one machine (--robots {}); start "
               "more elsewhere and use --workers external\n",
               kMaxLocalWorkers, args.robots);
    return 2;
  }
  auto session = OpenSession(args.db, args.dds, args.workers, args.robots, {}, args.log_level, 1,
                             0.0, op, exit_code);
  if (!session) return exit_code;
  fmt::print(stderr,
             "serving: submit jobs with `guidefleet submit SCENE... --db {}`; Ctrl-C stops\n",
             args.db);
  orchestrator::ServedJobOptions served = args.overlap;
  if (!args.execution.empty()) served.execution = core::kExecutionPaceNames.Parse(args.execution);
  auto report = orchestrator::RunService(
      *session->fleet, *session->ledger, StopFlag(),
      [&](const std::string& line) { session->Progress(line); }, served);
  session->fleet->BeginShutdown();
  session->recorder->Flush();
  if (!report.ok()) {
    fmt::print(stderr, "guidefleet serve: {}\n", report.message());
    return 1;
  }
  fmt::print("served {} jobs ({} interrupted); recorded to {}\n", report->done, report->interrupted,
             args.db);
  return 0;
}

struct SubmitArgs {
  std::vector<std::string> scenes;
  std::string jobs_file;
  std::string guidance = "operator";
  std::string planner = "rrt";
  double time_limit_s = 300.0;
  double push_time_limit_s = 10.0;
  std::string budget_clock = "wall";
  std::string physics = "fast";
  uint64_t seed = 1;
  std::string db = "guidefleet.db";
};

using orchestrator::Submission;

int RunSubmit(const SubmitArgs& args) {
  const Submission defaults{
      "",
      {*core::kJobGuidanceNames.Parse(args.guidance), *core::kPlannerNames.Parse(args.planner),
       *core::kBudgetClockNames.Parse(args.budget_clock), *core::kPhysicsNames.Parse(args.physics),
       args.time_limit_s, args.push_time_limit_s},
      args.seed};
  std::vector<Submission> submissions;
  for (const std::string& scene : args.scenes) {
    Submission s = defaults;
    s.scene = scene;
    submissions.push_back(s);
  }
  if (!args.jobs_file.empty()) {
    auto more = orchestrator::ReadJobsFile(args.jobs_file, defaults);
    if (!more.ok()) {
      fmt::print(stderr, "{}\n", more.message());
      return 2;
    }
    submissions.insert(submissions.end(), more->begin(), more->end());
  }
  if (submissions.empty()) {
    fmt::print(stderr, "guidefleet submit: give scenes or --jobs FILE\n");
    return 2;
  }
  auto store = analytics::JobStore::Open(args.db);
  if (!store.ok()) {
    fmt::print(stderr, "{}\n", store.message());
    return 1;
  }
  for (const Submission& s : submissions) {
    auto scene = sim::LoadSceneSpec(s.scene);
    if (!scene.ok()) {
      fmt::print(stderr, "{}\n", scene.message());
      return 2;
    }
    if (core::Status st = orchestrator::Submit(**store, *scene, s.settings, s.seed); !st.ok()) {
      fmt::print(stderr, "{}\n", st.message());
      return 1;
    }
    fmt::print("submitted {} ({} guidance, {}, {:.0f} s)\n", scene->name,
               core::kJobGuidanceNames.Name(s.settings.guidance),
               core::kPlannerNames.Name(s.settings.planner), s.settings.time_limit_s);
  }
  return 0;
}

}  // namespace

void RegisterFleetCommands(CLI::App& root, int& exit_code, char** argv) {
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
  run->add_flag("--lookahead", run_args->lookahead,
                "Every condition's robots ask for their next action while planning this one "
                "(the experiment's `lookahead`)");
  run->add_flag("--speculate", run_args->speculate,
                "Every condition's robots plan the reach while they wait for an answer (the "
                "experiment's `speculate`)");
  run->add_flag("--suggest", run_args->suggest,
                "Every condition's requests carry a suggested action, the paper's heuristic (the "
                "experiment's `suggest`)");
  run->add_option("--fallback-after", run_args->fallback_after_s,
                  "Seconds after which a robot with no answer follows its suggestion (needs "
                  "--suggest or the experiment's `suggest`; recorded as the source \"fallback\")")
      ->check(kPositive);
  run->add_option("--reach-first", run_args->reach_first_s,
                  "Seconds every condition's robots try the reach before asking for guidance (the "
                  "experiment's `reach_first_s`; docs/planning.md)")
      ->check(kPositive);
  run->add_option("--execution", run_args->execution,
                  "How simulated robots execute: fast, or realtime (a push takes as long as a real "
                  "one; execution never counts against the time limit)")
      ->check(CLI::IsMember(core::kExecutionPaceNames.Names()));
  run->add_flag("--resume", run_args->resume,
                "Finish the newest unfinished run of this experiment in --db");
  run->add_option("--seed", run_args->seed,
                  "The experiment's seed instead of the file's `seed` (job k of the file gets "
                  "SEED + k; recorded with the experiment): the same conditions on other draws")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--worker-log-level", run_args->log_level, "Log level of the local workers")
      ->capture_default_str();
  run_args->dds.Register(*run, "DDS domain id", /*secured=*/true);
  run_args->op.Register(*run,
                        "Who answers the robots: synthetic, or human at the terminal (default: the "
                        "experiment's [operator] kind)");
  run->callback([run_args, &exit_code] { exit_code = RunExperiment(*run_args); });

  auto serve_args = std::make_shared<ServeArgs>();
  CLI::App* serve = root.add_subcommand("serve",
                                        "The long-running fleet: jobs arrive with `guidefleet "
                                        "submit` and run as workers free up; Ctrl-C "
                                        "stops cleanly");
  serve
      ->add_option("--robots", serve_args->robots,
                   "Local workers to start (at most 64), or with --workers external the workers "
                   "to wait for")
      ->check(CLI::Range(1, kMaxExternalWorkers))
      ->capture_default_str();
  serve
      ->add_option("--workers", serve_args->workers,
                   "local: start worker processes here; external: wait for workers")
      ->check(CLI::IsMember({"local", "external"}))
      ->capture_default_str();
  serve
      ->add_option("--db", serve_args->db, "SQLite database to record to and take submissions from")
      ->capture_default_str();
  serve->add_option("--worker-log-level", serve_args->log_level, "Log level of the local workers")
      ->capture_default_str();
  serve->add_flag("--lookahead", serve_args->overlap.lookahead,
                  "Robots ask for their next action while planning this one (docs/planning.md)");
  serve->add_flag("--speculate", serve_args->overlap.speculate,
                  "Robots plan the reach while they wait for an answer");
  serve->add_flag("--suggest", serve_args->overlap.suggest,
                  "Every request carries a suggested action (the paper's heuristic), staged at the "
                  "terminal: Enter accepts it");
  serve
      ->add_option("--fallback-after", serve_args->overlap.fallback_after_s,
                   "Seconds after which a robot with no answer follows its suggestion (needs "
                   "--suggest)")
      ->check(kPositive)
      ->needs(serve->get_option("--suggest"));
  serve
      ->add_option("--reach-first", serve_args->overlap.reach_first_s,
                   "Seconds every robot tries the reach before asking for guidance "
                   "(docs/planning.md)")
      ->check(kPositive);
  serve
      ->add_option("--execution", serve_args->execution,
                   "How simulated robots execute: fast, or realtime")
      ->check(CLI::IsMember(core::kExecutionPaceNames.Names()));
  serve_args->dds.Register(*serve, "DDS domain id", /*secured=*/true);
  serve_args->op.Register(*serve,
                          "Who answers the robots: human at the terminal (default) or synthetic");
  serve
      ->add_option("--allocator", serve_args->allocator,
                   "The allocator to run on: auto restarts serve on jemalloc when it is installed "
                   "and nothing else is preloaded (a large fleet's memory stays flat on it; "
                   "docs/deployment.md), jemalloc insists, glibc runs as started")
      ->check(CLI::IsMember(kAllocatorChoiceNames.Names()))
      ->capture_default_str();
  serve->callback([serve_args, &exit_code, argv] { exit_code = RunServe(*serve_args, argv); });

  auto submit_args = std::make_shared<SubmitArgs>();
  CLI::App* submit = root.add_subcommand(
      "submit", "Queue jobs for a running `guidefleet serve` on the same database");
  submit->add_option("scenes", submit_args->scenes,
                     "Scene files, or builtin:paper-s1 ... builtin:paper-s10");
  submit->add_option("--jobs", submit_args->jobs_file, "A JSON list of jobs (docs/experiments.md)")
      ->check(CLI::ExistingFile);
  submit->add_option("--guidance", submit_args->guidance, core::kJobGuidanceNames.List())
      ->check(CLI::IsMember(core::kJobGuidanceNames.Names()))
      ->capture_default_str();
  submit->add_option("--planner", submit_args->planner, core::kPlannerNames.List())
      ->check(CLI::IsMember(core::kPlannerNames.Names()))
      ->capture_default_str();
  submit->add_option("--time-limit", submit_args->time_limit_s, "T_overall (s)")
      ->check(kPositive)
      ->capture_default_str();
  submit->add_option("--push-time-limit", submit_args->push_time_limit_s, "T_pushing (s)")
      ->check(kPositive)
      ->capture_default_str();
  submit->add_option("--budget-clock", submit_args->budget_clock, core::kBudgetClockNames.List())
      ->check(CLI::IsMember(core::kBudgetClockNames.Names()))
      ->capture_default_str();
  submit
      ->add_option("--physics", submit_args->physics,
                   "Physics the planners simulate with: " + core::kPhysicsNames.List())
      ->check(CLI::IsMember(core::kPhysicsNames.Names()))
      ->capture_default_str();
  submit->add_option("--seed", submit_args->seed, "Seed of the jobs")->capture_default_str();
  submit->add_option("--db", submit_args->db, "The database `guidefleet serve` uses")
      ->capture_default_str();
  submit->callback([submit_args, &exit_code] { exit_code = RunSubmit(*submit_args); });
}

}  // namespace gf::cli

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include <core/geometry2d.h>
#include <worker/geometry/approach_states.h>
#include <worker/grtc/grtc.h>
#include <worker/grtc/speculative_reach.h>
#include <worker/guidance/lookahead.h>
#include <worker/guidance/remote_guidance.h>
#include <worker/planning/kinodynamic_planner.h>

namespace gf::worker::grtc {
namespace {

using geometry::ApproachState;
using geometry::ApproachStates;
using planning::KinodynamicPlanner;
using planning::PlanResult;
using planning::PlanStatus;

core::Pose2 RobotIn(const sim::WorldModel& model, const sim::WorldState& state) {
  const double* q = state.qpos.data() + model.robot_qpos();
  return {q[0], q[1], q[2]};
}

planning::PlannerSettings Settings(const GrtcOptions& o, double speed, double goal_bias,
                                   bool approximate) {
  planning::PlannerSettings s;
  s.kind = o.planner;
  s.max_speed = speed;
  s.max_turn_rate = speed;
  s.control_step_s = o.control_step_s;
  s.min_steps = o.min_control_steps;
  s.max_steps = o.max_control_steps;
  s.goal_bias = goal_bias;
  s.accept_approximate = approximate;
  s.seed = o.seed;
  return s;
}

// The outcome of planning one push: approach and push plans, or why not.
struct ActionPlan {
  core::ActionOutcome outcome = core::ActionOutcome::kApproachFailed;
  planning::Plan approach;
  planning::Plan push;
  std::string approach_kind;
  double approach_s = 0.0;
  double push_s = 0.0;
};

class Run {
 public:
  Run(const sim::WorldModel& model, guidance::GuidanceSource& source, const GrtcOptions& options,
      ProgressObserver* observer)
      : model_(model),
        source_(source),
        o_(options),
        observer_(observer),
        own_robot_(options.robot == nullptr
                       ? std::make_unique<SimRobot>(model, options.reality_gap, options.execution,
                                                    options.cancel)
                       : nullptr),
        robot_(options.robot != nullptr ? *options.robot : *own_robot_),
        view_(model) {}

  // Algorithm 1: while T_overall lasts, ask for the next high-level action and try each push
  // (NextAction, Push); a reach ends guidance; then the final reach (FinalReach).
  RunResult Go();

 private:
  double Left() const { return o_.time_limit_s - used_; }
  void Report(const std::string& phase, const std::string& message) {
    if (observer_ != nullptr) observer_->OnProgress({phase, message, used_, o_.time_limit_s});
  }
  planning::StopCondition Stop(double budget_s, const std::atomic<bool>* cancel,
                               const std::string& phase) {
    planning::StopCondition stop;
    stop.clock = o_.clock;
    stop.budget_s = budget_s;
    stop.cancel = cancel != nullptr ? cancel : o_.cancel;
    stop.max_iterations = o_.max_iterations_per_call;
    if (observer_ != nullptr && o_.threads <= 1) {
      stop.on_progress = [this, phase](double s) {
        observer_->OnProgress({phase, "planning", used_ + s, o_.time_limit_s});
      };
    }
    return stop;
  }
  guidance::Observation Observe(const sim::WorldState& q);
  ActionPlan PlanPushes(const sim::WorldState& q, const core::HighLevelAction& a,
                        const std::vector<ApproachState>& candidates, int thread, int threads,
                        std::atomic<bool>* done);
  ActionPlan PlanAction(const sim::WorldState& q, const core::HighLevelAction& a,
                        const std::vector<ApproachState>& candidates);

  // The steps of Go. A step that can end the run early says so and sets the run's failure.

  // The run's description (scene, planner, guidance, limits, backend), before anything happens.
  RunResult Describe() const;
  // Activates the robot and records where it starts; false when it is not ready.
  bool Activate(RunResult& result);
  // Appends a decided action to the run and tells the observer.
  void Log(RunResult& result, const ActionRecord& record);
  // Plans the reach from q within budget_s (approximate plans allowed), records the call as
  // `phase` and charges its time to T_overall and the reach phase.
  PlanResult PlanReach(const sim::WorldState& q, double budget_s, const std::string& phase,
                       RunResult& result);
  // With `reach_first_s`, for a source that guides: plans the reach from the start for that long.
  // An exact plan is returned in `solved` and logged as the run's one action. False when the run
  // must end (the robot cannot be read, or the run was cancelled).
  bool ReachFirst(RunResult& result, std::optional<PlanResult>& solved);
  // Asks the guidance source for the next high-level action from state q; its decision time counts
  // against T_overall. With `speculate`, plans the reach meanwhile: an exact one found before the
  // answer is returned in `solved` (the record is then that reach's).
  ActionRecord NextAction(guidance::Observation& obs, const sim::WorldState& q, RunResult& result,
                          std::optional<PlanResult>& solved);
  // "push o4 -> (1.550, 0.120)" ("push ?" for an object that cannot be moved), for progress.
  std::string Label(const core::HighLevelAction& a) const;
  // Why a proposed push cannot be tried (appended to its note), or none.
  std::optional<std::string> Rejection(const core::HighLevelAction& a) const;
  // One proposed push from state q: checked, approach + push planned within T_pushing and, when
  // both are found, executed; logs the record with its outcome. True when the run must end.
  bool Push(const sim::WorldState& q, const guidance::Observation& obs, ActionRecord& record,
            RunResult& result);
  // Executes a planned approach and push and backs off; sets record.outcome. True when the run
  // must end (a safety violation or an emergency stop).
  bool ExecutePush(const ActionPlan& plan, const std::string& label, ActionRecord& record,
                   RunResult& result);
  // After guidance: plans the reach with what is left of T_overall and executes it, unless the
  // run was cancelled or T_overall is spent.
  void FinalReach(RunResult& result);
  // Executes the reach plan; success when the goal ends in the gripper.
  void ExecuteReach(const PlanResult& reach, RunResult& result);
  // Carries out controls on the robot, counting the time as execution.
  Execution Execute(const std::vector<sim::ControlSegment>& controls, RunResult& result) {
    const core::Stopwatch watch;
    Execution exec = robot_.Execute(controls, PoseSink());
    result.executing_s += watch.wall_s();
    Executed(exec);
    return exec;
  }
  // Deactivates the robot and fills the run's final state, path and times.
  void Finish(RunResult& result);

  const sim::WorldModel& model_;
  guidance::GuidanceSource& source_;
  const GrtcOptions& o_;
  ProgressObserver* observer_;
  std::unique_ptr<SimRobot> own_robot_;
  RobotBackend& robot_;
  sim::World view_;  // reads poses out of states
  void Executed(const Execution& exec) {
    path_.insert(path_.end(), exec.robot_path.begin(), exec.robot_path.end());
  }
  void Record(const std::string& phase, const PlanResult& r) {
    const std::lock_guard<std::mutex> lock(calls_mutex_);
    calls_made_.push_back({phase, std::string(planning::PlanStatusName(r.status)),
                           o_.clock == core::BudgetClock::kWall ? r.wall_s : r.cpu_s, r.counts});
  }
  bool Cancelled() const { return o_.cancel != nullptr && o_.cancel->load(); }
  // The state to plan from; none when the robot cannot be read (the run stops, cancelled).
  std::optional<sim::WorldState> Read(RunResult& result) {
    auto state = robot_.ReadState();
    if (state.ok()) return std::move(state).value();
    result.failure = RunFailure::kCancelled;
    result.failure_detail = state.message();
    return std::nullopt;
  }
  WorldSink PoseSink() {
    if (observer_ == nullptr) return {};
    return [this](const sim::World& w) { observer_->OnPose(w.RobotPose(), w.ObjectPoses()); };
  }

  double used_ = 0.0;
  uint64_t calls_ = 0;
  std::vector<core::Vec2> path_;
  std::mutex calls_mutex_;
  std::vector<PlanningCall> calls_made_;
};

guidance::Observation Run::Observe(const sim::WorldState& q) {
  view_.SetState(q);
  guidance::Observation obs;
  obs.scene = &model_.scene();
  obs.robot = view_.RobotPose();
  obs.objects = view_.ObjectPoses();
  obs.time_left_s = Left();
  return obs;
}

ActionPlan Run::PlanPushes(const sim::WorldState& q, const core::HighLevelAction& a,
                           const std::vector<ApproachState>& candidates, int thread, int threads,
                           std::atomic<bool>* done) {
  ActionPlan out;
  planning::ApproachGoal approach_goal;
  std::vector<std::string> kinds;
  for (size_t i = static_cast<size_t>(thread); i < candidates.size();
       i += static_cast<size_t>(threads)) {
    approach_goal.poses.push_back(candidates[i].pose);
    kinds.push_back(candidates[i].kind);
  }
  if (approach_goal.poses.empty()) return out;
  const uint64_t call = calls_ + static_cast<uint64_t>(thread) * 2;
  KinodynamicPlanner approach_planner(model_,
                                      Settings(o_, o_.push_speed, o_.approach_goal_bias, false));
  const PlanResult approach = approach_planner.Solve(
      q, approach_goal, Stop(std::min(o_.push_time_limit_s, Left()), done, "approach"), call);
  out.approach_s = o_.clock == core::BudgetClock::kWall ? approach.wall_s : approach.cpu_s;
  Record("approach", approach);
  if (approach.status != PlanStatus::kExact) return out;
  // Which approaching state was reached.
  const core::Pose2 reached = RobotIn(model_, approach.plan.end);
  double best = 1e9;
  for (size_t i = 0; i < approach_goal.poses.size(); ++i) {
    const core::Pose2& p = approach_goal.poses[i];
    const double d = std::hypot(reached.x - p.x, reached.y - p.y) + std::abs(reached.yaw - p.yaw);
    if (d < best) {
      best = d;
      out.approach_kind = kinds[i];
    }
  }
  out.approach = approach.plan;
  planning::PushGoal push_goal{a.object, a.target, planning::kPushRadius, reached};
  KinodynamicPlanner push_planner(model_, Settings(o_, o_.push_speed, o_.push_goal_bias, false));
  const PlanResult push =
      push_planner.Solve(approach.plan.end, push_goal,
                         Stop(std::min(o_.push_time_limit_s, Left()), done, "push"), call + 1);
  out.push_s = o_.clock == core::BudgetClock::kWall ? push.wall_s : push.cpu_s;
  Record("push", push);
  if (push.status != PlanStatus::kExact) {
    out.outcome = core::ActionOutcome::kPushFailed;
    return out;
  }
  out.push = push.plan;
  out.outcome = core::ActionOutcome::kSucceeded;
  if (done != nullptr) done->store(true);
  return out;
}

ActionPlan Run::PlanAction(const sim::WorldState& q, const core::HighLevelAction& a,
                           const std::vector<ApproachState>& candidates) {
  const int threads = std::clamp(o_.threads, 1, static_cast<int>(candidates.size()));
  ActionPlan result;
  if (threads == 1) {
    result = PlanPushes(q, a, candidates, 0, 1, nullptr);
  } else {
    std::atomic<bool> done{false};
    std::vector<ActionPlan> plans(static_cast<size_t>(threads));
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) {
      pool.emplace_back([&, t] {
        plans[static_cast<size_t>(t)] = PlanPushes(q, a, candidates, t, threads, &done);
      });
    }
    for (std::thread& thread : pool) thread.join();
    // The first success wins, else a reached approach; the action costs the longest thread's time.
    auto pick = [&](core::ActionOutcome outcome) {
      return std::find_if(plans.begin(), plans.end(),
                          [&](const ActionPlan& p) { return p.outcome == outcome; });
    };
    auto winner = pick(core::ActionOutcome::kSucceeded);
    if (winner == plans.end()) winner = pick(core::ActionOutcome::kPushFailed);
    result = winner == plans.end() ? plans.front() : *winner;
    for (const ActionPlan& p : plans) {
      result.approach_s = std::max(result.approach_s, p.approach_s);
      result.push_s = std::max(result.push_s, p.push_s);
    }
  }
  calls_ += 2 * static_cast<uint64_t>(threads);
  return result;
}

RunResult Run::Describe() const {
  RunResult result;
  result.scene = model_.scene().name;
  result.planner = std::string(planning::PlannerName(o_.planner));
  result.guidance = source_.Name();
  result.guidance_parameters = source_.Parameters();
  result.seed = o_.seed;
  result.clock = o_.clock;
  result.time_limit_s = o_.time_limit_s;
  result.push_time_limit_s = o_.push_time_limit_s;
  result.hand = std::string(core::kHandNames.Name(model_.scene().hand));
  result.physics = model_.settings().Describe();
  result.backend = std::string(robot_.Name());
  result.execution = std::string(core::kExecutionPaceNames.Name(o_.execution));
  result.lookahead = o_.lookahead && source_.WaitsForSomeone();
  result.speculate = o_.speculate && source_.WaitsForSomeone();
  result.reach_first_s = source_.Name() == "none" ? 0.0 : std::max(0.0, o_.reach_first_s);
  return result;
}

PlanResult Run::PlanReach(const sim::WorldState& q, double budget_s, const std::string& phase,
                          RunResult& result) {
  KinodynamicPlanner planner(model_, Settings(o_, o_.reach_speed, o_.reach_goal_bias, true));
  const PlanResult reach =
      planner.Solve(q, planning::ReachGoal{}, Stop(budget_s, nullptr, "reach"), calls_++);
  const double spent = o_.clock == core::BudgetClock::kWall ? reach.wall_s : reach.cpu_s;
  Record(phase, reach);
  used_ += spent;
  result.phases.reach_s += spent;
  return reach;
}

bool Run::ReachFirst(RunResult& result, std::optional<PlanResult>& solved) {
  const double budget = std::min(result.reach_first_s, Left());
  if (budget <= 0.0) return true;
  const std::optional<sim::WorldState> q = Read(result);
  if (!q) return false;
  const bool ask_ahead = o_.lookahead && source_.WaitsForSomeone() && Left() - budget > 0.0;
  if (ask_ahead) {
    // The first action is asked for already, so that the operator decides while the robot tries.
    source_.LookAhead(guidance::AsItStands(
        Observe(*q), fmt::format("its first try at the reach ({:g} s)", budget), Left() - budget));
    Report("reach",
           fmt::format("trying the reach for {:.1f} s, asking {} ahead", budget, source_.Name()));
  } else {
    Report("reach",
           fmt::format("trying the reach for {:.1f} s before asking {}", budget, source_.Name()));
  }
  const PlanResult reach = PlanReach(*q, budget, "reach_first", result);
  if (reach.status == PlanStatus::kCancelled) {
    result.failure = RunFailure::kCancelled;
    result.failure_detail = "cancelled while trying the reach first";
    return false;
  }
  if (reach.status != PlanStatus::kExact) return true;
  if (ask_ahead) source_.SolvedOnItsOwn();  // before the reach is executed
  ActionRecord record;
  record.action = core::HighLevelAction::Reach();
  record.source = "reach_first";
  record.note =
      fmt::format("an exact reach within the first {:.1f} s, before any guidance", budget);
  record.planning_time_s = o_.clock == core::BudgetClock::kWall ? reach.wall_s : reach.cpu_s;
  Log(result, record);
  result.solved_first = true;
  solved = reach;
  return true;
}

bool Run::Activate(RunResult& result) {
  const core::Status ready = robot_.Activate();
  path_.push_back(robot_.world().RobotPose().position());
  if (ready.ok()) return true;
  result.failure = RunFailure::kCancelled;
  result.failure_detail = ready.message();
  return false;
}

void Run::Log(RunResult& result, const ActionRecord& record) {
  result.actions.push_back(record);
  if (observer_ != nullptr) observer_->OnAction(record);
}

ActionRecord Run::NextAction(guidance::Observation& obs, const sim::WorldState& q,
                             RunResult& result, std::optional<PlanResult>& solved) {
  // Speculation seeds lie apart from the other calls' (calls_ counts those).
  constexpr uint64_t kSpeculationSeeds = uint64_t{1} << 32;
  std::optional<SpeculativeReach> speculation;
  if (o_.speculate && source_.WaitsForSomeone() && Left() > 0.0) {
    speculation.emplace(model_, Settings(o_, o_.reach_speed, o_.reach_goal_bias, false), q, Left(),
                        kSpeculationSeeds + static_cast<uint64_t>(result.speculations));
    obs.solved = &speculation->found();
    Report("speculate", "asking " + source_.Name() + " for the next action; planning the reach");
  } else {
    Report("guidance", "asking " + source_.Name() + " for the next action");
  }
  const core::Stopwatch decide;
  const guidance::Decision decision = source_.Next(obs);
  const double decision_time = decide.Elapsed(o_.clock) + decision.extra_time_s;
  used_ += decision_time;
  result.phases.guidance_s += decision_time;

  ActionRecord record;
  record.action = decision.action;
  record.source = decision.source.empty() ? source_.Name() : decision.source;
  record.note = decision.note;
  record.decision_time_s = decision_time;
  record.request_id = decision.request_id;
  record.basis = decision.basis;
  if (speculation) {
    const PlanResult reach = speculation->Stop();
    result.speculating_s += speculation->wall_s();
    ++result.speculations;
    Record("speculative_reach", reach);
    if (reach.status == PlanStatus::kExact) {
      solved = reach;
      if (!decision.note.starts_with(guidance::kSolvedOnItsOwn))
        record.note += "; not used: " + std::string(guidance::kSolvedOnItsOwn);
      record.action = core::HighLevelAction::Reach();
      record.source = "speculation";
    }
  }
  return record;
}

std::string Run::Label(const core::HighLevelAction& a) const {
  const core::Scene& scene = model_.scene();
  const bool known = a.object < scene.objects.size() && !scene.objects[a.object].goal;
  return fmt::format("push {} -> ({:.3f}, {:.3f})", known ? scene.objects[a.object].name : "?",
                     a.target.x(), a.target.y());
}

std::optional<std::string> Run::Rejection(const core::HighLevelAction& a) const {
  const core::Scene& scene = model_.scene();
  if (a.object >= scene.objects.size() || scene.objects[a.object].goal) {
    return " (not a movable object)";
  }
  if (!core::Contains(core::Interior(scene.shelf), a.target)) return " (target off the shelf)";
  return std::nullopt;
}

bool Run::Push(const sim::WorldState& q, const guidance::Observation& obs, ActionRecord& record,
               RunResult& result) {
  const core::HighLevelAction& a = record.action;
  const std::string label = Label(a);
  if (const std::optional<std::string> why = Rejection(a)) {
    record.outcome = core::ActionOutcome::kRejected;
    record.note += *why;
    Log(result, record);
    Report("guidance", label + ": rejected");
    return false;
  }
  const std::vector<ApproachState> candidates =
      ApproachStates(model_.scene(), a.object, obs.objects[a.object], a.target);
  if (candidates.empty()) {
    record.outcome = core::ActionOutcome::kNoApproach;
    Log(result, record);
    Report("approach", label + ": no approaching state clear of the shelf");
    return false;
  }
  if (o_.lookahead && source_.WaitsForSomeone())
    source_.LookAhead(guidance::ExpectedAfter(obs, a, Left()));
  Report("approach", label + ": planning");
  const ActionPlan plan = PlanAction(q, a, candidates);
  used_ += plan.approach_s + plan.push_s;
  if (plan.outcome == core::ActionOutcome::kSucceeded && o_.lookahead &&
      source_.WaitsForSomeone()) {
    const guidance::Observation end = Observe(plan.push.end);
    source_.LookAhead(guidance::PredictedAfter(obs, a, end.robot, end.objects, Left()));
  }
  result.phases.approach_s += plan.approach_s;
  result.phases.push_s += plan.push_s;
  record.planning_time_s = plan.approach_s + plan.push_s;
  record.approach_kind = plan.approach_kind;
  record.outcome = plan.outcome;
  const bool aborted =
      plan.outcome == core::ActionOutcome::kSucceeded && ExecutePush(plan, label, record, result);
  Report("execute", label + ": " + std::string(core::ActionOutcomeName(*record.outcome)));
  Log(result, record);
  return aborted;
}

bool Run::ExecutePush(const ActionPlan& plan, const std::string& label, ActionRecord& record,
                      RunResult& result) {
  Report("execute", label + ": executing");
  Execution exec = Execute(plan.approach.controls, result);
  if (exec.ok()) exec = Execute(plan.push.controls, result);
  if (IsSafetyViolation(exec.failure)) {
    record.outcome = core::ActionOutcome::kExecutionInvalid;
    result.failure = RunFailure::kExecution;
    result.execution_failure = std::string(ExecutionFailureName(exec.failure));
    result.failure_detail = "executing " + label + ": " + exec.detail;
    return true;
  }
  if (exec.failure == ExecutionFailure::kEmergencyStop) {
    record.outcome = core::ActionOutcome::kExecutionMissed;
    record.note += " (stopped: " + exec.detail + ")";
    result.failure = RunFailure::kCancelled;
    result.failure_detail = "executing " + label + ": " + exec.detail;
    return true;
  }
  if (!exec.ok()) {
    // Stopped on the way (deviation, motion capture lost): the robot goes on from where it
    // stands, as after a push that missed.
    record.outcome = core::ActionOutcome::kExecutionMissed;
    record.note += " (stopped: " + exec.detail + ")";
  } else if (planning::GoalDistance(robot_.world(), planning::PushGoal{record.action.object,
                                                                       record.action.target,
                                                                       planning::kPushRadius,
                                                                       {}}) > 0.0) {
    record.outcome = core::ActionOutcome::kExecutionMissed;
  } else {
    ++result.actions_succeeded;
  }
  const core::Stopwatch backing_off;
  robot_.BackOff(o_.backoff_m);
  result.executing_s += backing_off.wall_s();
  return false;
}

void Run::FinalReach(RunResult& result) {
  if (Cancelled()) {
    result.failure = RunFailure::kCancelled;
    result.failure_detail = "cancelled";
    return;
  }
  if (Left() <= 0.0 && (result.actions.empty() || !result.actions.back().action.is_reach())) {
    result.failure = RunFailure::kTimeLimit;
    result.failure_detail = "T_overall was spent during guidance and pushing";
    return;
  }
  const double budget = Left();
  if (budget <= 0.0) {
    result.failure = RunFailure::kTimeLimit;
    result.failure_detail = "T_overall was spent before the reach could be planned";
    return;
  }
  Report("reach", fmt::format("planning the reach with {:.1f} s left", budget));
  const std::optional<sim::WorldState> q = Read(result);
  if (!q) return;
  const PlanResult reach = PlanReach(*q, budget, "reach", result);
  result.reach_status = std::string(planning::PlanStatusName(reach.status));
  if (reach.status == PlanStatus::kCancelled) {
    result.failure = RunFailure::kCancelled;
    result.failure_detail = "cancelled while planning the reach";
    return;
  }
  if (!reach.has_plan()) {
    result.failure = RunFailure::kPlanning;
    result.failure_detail = "no reach plan: " + result.reach_status +
                            (reach.problem.empty() ? "" : ": " + reach.problem);
    return;
  }
  ExecuteReach(reach, result);
}

void Run::ExecuteReach(const PlanResult& reach, RunResult& result) {
  Report("execute", "executing the reach");
  const Execution exec = Execute(reach.plan.controls, result);
  const bool reached = exec.ok() && robot_.world().GoalInGripper();
  if (reached) {
    result.success = true;
    return;
  }
  if (exec.failure == ExecutionFailure::kEmergencyStop) {
    result.failure = RunFailure::kCancelled;
    result.failure_detail = "executing the reach: " + exec.detail;
    return;
  }
  // Execution that broke a rule or was stopped, or an exact plan that missed, is an execution
  // failure (the reality gap's doing); an approximate plan that does not reach the goal is a
  // planning failure.
  result.failure = !exec.ok() || reach.status == PlanStatus::kExact ? RunFailure::kExecution
                                                                    : RunFailure::kPlanning;
  if (result.failure == RunFailure::kExecution) {
    result.execution_failure =
        exec.ok() ? "missed_goal" : std::string(ExecutionFailureName(exec.failure));
  }
  result.failure_detail =
      !exec.ok() ? "executing the reach: " + exec.detail
                 : fmt::format("the reach ends {:.3f} m short of the goal",
                               planning::GoalDistance(robot_.world(), planning::ReachGoal{}));
}

void Run::Finish(RunResult& result) {
  source_.RunEnded();
  robot_.Deactivate();
  const sim::World& w = robot_.world();
  result.final_robot = w.RobotPose();
  result.final_objects = w.ObjectPoses();
  result.robot_path = path_;
  result.planning_time_s = used_;
  result.guidance_time_s = result.phases.guidance_s;
  result.waiting = source_.Waiting();
  result.idle_time_s = result.waiting.waiting_s;
  result.planning_calls = calls_made_;
  for (const PlanningCall& call : calls_made_) result.counts += call.counts;
}

RunResult Run::Go() {
  const core::Stopwatch watch;
  RunResult result = Describe();
  bool aborted = !Activate(result);  // the run ends early, its failure already set
  std::optional<core::ActionOutcome> last;
  std::optional<core::HighLevelAction> last_action;
  std::optional<PlanResult> solved;  // an exact reach found first or while waiting
  if (!aborted) aborted = !ReachFirst(result, solved);
  while (!aborted && !solved) {
    if (Left() <= 0.0 || Cancelled()) break;
    const std::optional<sim::WorldState> q = Read(result);
    if (!q) {
      aborted = true;
      break;
    }
    guidance::Observation obs = Observe(*q);
    obs.actions_so_far = static_cast<size_t>(result.actions_proposed);
    obs.last_outcome = last;
    obs.last_action = last_action;
    ActionRecord record = NextAction(obs, *q, result, solved);
    if (record.action.is_reach()) {
      Log(result, record);
      break;
    }
    ++result.actions_proposed;
    aborted = Push(*q, obs, record, result);
    last = record.outcome;
    last_action = record.action;
  }
  if (solved && !aborted && !Cancelled()) {
    result.reach_status = std::string(planning::PlanStatusName(solved->status));
    result.solved_while_waiting = !result.solved_first;
    ExecuteReach(*solved, result);
  } else if (!aborted) {
    FinalReach(result);
  }
  Finish(result);
  result.wall_time_s = watch.wall_s();
  Report("done",
         result.success ? "success" : "failure: " + std::string(RunFailureName(result.failure)));
  return result;
}

}  // namespace

std::string_view RunFailureName(RunFailure failure) {
  switch (failure) {
    case RunFailure::kNone:
      return "none";
    case RunFailure::kPlanning:
      return "planning";
    case RunFailure::kExecution:
      return "execution";
    case RunFailure::kTimeLimit:
      return "time_limit";
    case RunFailure::kCancelled:
      return "cancelled";
  }
  return "?";
}

RunResult RunGrtc(const sim::WorldModel& model, guidance::GuidanceSource& source,
                  const GrtcOptions& options, ProgressObserver* observer) {
  return Run(model, source, options, observer).Go();
}

}  // namespace gf::worker::grtc

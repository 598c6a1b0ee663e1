#include <cmath>
#include <map>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <core/clock.h>
#include <orchestrator/dispatcher.h>
#include <orchestrator/experiment_runner.h>
#include <orchestrator/time_left.h>

namespace gf::orchestrator {
namespace {

constexpr double kNoWorkersTimeout_s = 30.0;

std::string Duration(double s) {
  if (s < 60.0) return fmt::format("{:.0f} s", s);
  return fmt::format("{:.0f} min {:02.0f} s", std::floor(s / 60.0), std::fmod(s, 60.0));
}

// "[elapsed] finished/total jobs done, ~T left | each robot's state, phase and time used".
std::string ProgressLine(double elapsed_s, int finished, int total,
                         const std::vector<WorkerInfo>& workers, double time_limit_s) {
  std::string line = "[" + Duration(elapsed_s) + "] " + std::to_string(finished) + "/" +
                     std::to_string(total) + " jobs done";
  if (finished < total) {
    std::vector<RunningJob> running;
    int alive = 0;
    for (const WorkerInfo& w : workers) {
      alive += w.alive;
      if (w.alive && !w.job_id.empty()) running.push_back({w.used_s, w.budget_s});
    }
    const int waiting = total - finished - static_cast<int>(running.size());
    line += ", ~" +
            Duration(EstimateTimeLeft(running, waiting, finished, alive, elapsed_s, time_limit_s)) +
            " left";
  }
  line += " |";
  for (const WorkerInfo& w : workers) {
    line += fmt::format(" {} {}{}{}{} {:.0f}/{:.0f} s", w.robot_id, w.alive ? "" : "LOST ",
                        core::kRobotStateNames.Name(w.state), w.phase.empty() ? "" : ":", w.phase,
                        w.used_s, w.budget_s);
  }
  return line;
}

}  // namespace

core::Result<RunReport> ExperimentRunner::Run(const Experiment& x, bool resume,
                                              const std::atomic<bool>& stop) {
  const double started = core::WallSeconds();
  std::vector<JobSpec> jobs = ExpandJobs(x);
  auto id = ledger_.Begin(x, jobs, resume);
  if (!id.ok()) return id.status();
  fleet_.SetExperiment(*id);
  RunReport report;
  report.experiment_id = *id;
  report.jobs = static_cast<int>(jobs.size());
  int done = 0;
  for (const JobSpec& j : jobs) done += j.status == "done";
  if (resume)
    progress_(std::to_string(done) + " of " + std::to_string(jobs.size()) + " jobs already done");
  double last_progress = 0.0;
  double no_workers_since = 0.0;

  // Groups in order: all jobs of (condition, repetition, group) run together.
  std::map<std::tuple<size_t, int, int>, std::vector<size_t>> groups;
  for (size_t i = 0; i < jobs.size(); ++i)
    groups[{jobs[i].condition, jobs[i].repetition, jobs[i].group}].push_back(i);
  for (const auto& [key, members] : groups) {
    const Condition& condition = x.conditions[std::get<0>(key)];
    Dispatcher dispatcher(fleet_, ledger_, x.rerun_on_worker_loss, progress_);
    for (size_t i : members) {
      const JobSpec& job = jobs[i];
      if (job.status == "done") continue;
      const JobSettings settings{
          condition.guidance,         condition.planner,       condition.budget_clock,
          condition.physics,          condition.time_limit_s,  condition.push_time_limit_s,
          condition.lookahead,        condition.speculate,     condition.suggest,
          condition.fallback_after_s, condition.reach_first_s, condition.execution};
      JobOrder order{job.id,         condition.scenes[job.scene_index],
                     job.scene_json, settings,
                     job.seed,       x.max_iterations};
      dispatcher.Add({job, std::move(order)});
    }
    while (!dispatcher.idle()) {
      if (stop) {
        dispatcher.CancelAll("the orchestrator was stopped");
        report.stopped = true;
        report.done = done + dispatcher.done();
        report.interrupted += dispatcher.interrupted();
        report.wall_s = core::WallSeconds() - started;
        ledger_.Finish(*id, "interrupted");
        return report;
      }
      dispatcher.Step(0.5);
      const double now = core::WallSeconds();
      const std::vector<WorkerInfo> workers = fleet_.Workers();
      bool any_alive = false;
      for (const WorkerInfo& w : workers) any_alive = any_alive || w.alive;
      if (any_alive) {
        no_workers_since = 0.0;
      } else if (no_workers_since == 0.0) {
        no_workers_since = now;
      } else if (now - no_workers_since > kNoWorkersTimeout_s) {
        ledger_.Finish(*id, "interrupted");
        return core::Status::Error("no live worker for " + Duration(kNoWorkersTimeout_s) +
                                   "; stopping");
      }
      if (now - last_progress >= 2.0) {
        last_progress = now;
        progress_(ProgressLine(now - started, done + dispatcher.done(),
                               static_cast<int>(jobs.size()), workers, x.time_limit_s));
      }
    }
    done += dispatcher.done();
    report.interrupted += dispatcher.interrupted();
  }
  report.done = done;
  report.wall_s = core::WallSeconds() - started;
  ledger_.Finish(*id, "finished");
  return report;
}

}  // namespace gf::orchestrator

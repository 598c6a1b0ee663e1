#include <cmath>
#include <cstdio>
#include <deque>
#include <map>

#include <spdlog/spdlog.h>

#include <core/clock.h>
#include <orchestrator/experiment_runner.h>

namespace gf::orchestrator {
namespace {

constexpr double kNoWorkersTimeout_s = 30.0;

std::string Duration(double s) {
  char buffer[32];
  if (s < 60.0) {
    std::snprintf(buffer, sizeof buffer, "%.0f s", s);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.0f min %02.0f s", std::floor(s / 60.0),
                  std::fmod(s, 60.0));
  }
  return buffer;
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
    std::deque<size_t> pending;
    for (size_t i : members) {
      if (jobs[i].status != "done") pending.push_back(i);
    }
    std::map<std::string, size_t> running;  // robot -> job index
    while (!pending.empty() || !running.empty()) {
      if (stop) {
        for (const auto& [robot, i] : running) {
          fleet_.Cancel(jobs[i].id, robot, "the orchestrator is stopping");
          jobs[i].status = "interrupted";
          ledger_.MarkInterrupted(jobs[i], robot, "the orchestrator was stopped");
          ++report.interrupted;
        }
        report.stopped = true;
        report.done = done;
        report.wall_s = core::WallSeconds() - started;
        ledger_.Finish(*id, "interrupted");
        return report;
      }
      for (const std::string& robot : fleet_.IdleWorkers()) {
        if (pending.empty()) break;
        if (running.count(robot) != 0) continue;
        const size_t i = pending.front();
        JobSpec& job = jobs[i];
        JobOrder order;
        order.job_id = job.id;
        order.scene = condition.scenes[job.scene_index];
        order.scene_json = job.scene_json;
        order.planner = condition.planner;
        order.guidance = condition.guidance;
        order.budget_clock = condition.budget_clock;
        order.time_limit_s = condition.time_limit_s;
        order.push_time_limit_s = condition.push_time_limit_s;
        order.seed = job.seed;
        order.max_iterations = x.max_iterations;
        if (core::Status s = fleet_.Assign(order, robot); !s.ok()) {
          spdlog::warn("cannot assign {} to {}: {}", job.id, robot, s.message());
          continue;
        }
        ++job.attempts;
        job.status = "running";
        ledger_.MarkRunning(job, robot);
        running[robot] = i;
        pending.pop_front();
        progress_("started " + job.id + " on " + robot);
      }
      if (const auto event = fleet_.NextEvent(0.5)) {
        if (const auto* finished = std::get_if<JobFinished>(&*event)) {
          auto it = running.find(finished->robot_id);
          if (it != running.end() && jobs[it->second].id == finished->job_id) {
            JobSpec& job = jobs[it->second];
            const bool by_operator = condition.guidance == "operator";
            if (core::Status s = ledger_.MarkDone(
                    job, finished->robot_id, finished->result_json,
                    by_operator ? std::optional<double>(finished->operator_time_s) : std::nullopt);
                !s.ok()) {
              spdlog::error("{}", s.message());
            }
            job.status = "done";
            ++done;
            running.erase(it);
            progress_("finished " + job.id + " on " + finished->robot_id);
          }
        } else if (const auto* lost = std::get_if<WorkerLost>(&*event)) {
          auto it = running.find(lost->robot_id);
          if (it != running.end()) {
            JobSpec& job = jobs[it->second];
            job.status = x.rerun_on_worker_loss ? "pending" : "interrupted";
            ledger_.MarkInterrupted(job, lost->robot_id, "worker " + lost->robot_id + " lost");
            ++report.interrupted;
            if (x.rerun_on_worker_loss) pending.push_front(it->second);
            progress_("worker " + lost->robot_id + " lost while running " + job.id +
                      (x.rerun_on_worker_loss ? "; it will run again" : ""));
            running.erase(it);
          }
        }
      }
      const double now = core::WallSeconds();
      bool any_alive = false;
      for (const WorkerInfo& w : fleet_.Workers()) any_alive = any_alive || w.alive;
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
        const double elapsed = now - started;
        std::string line = "[" + Duration(elapsed) + "] " + std::to_string(done) + "/" +
                           std::to_string(jobs.size()) + " jobs done";
        if (done > 0 && done < static_cast<int>(jobs.size())) {
          line += ", ~" + Duration(elapsed / done * (static_cast<double>(jobs.size()) - done)) +
                  " left";
        }
        line += " |";
        for (const WorkerInfo& w : fleet_.Workers()) {
          char times[48];
          std::snprintf(times, sizeof times, " %.0f/%.0f s", w.used_s, w.budget_s);
          line += " " + w.robot_id + " " + (w.alive ? "" : "LOST ") + w.state +
                  (w.phase.empty() ? "" : ":" + w.phase) + times;
        }
        progress_(line);
      }
    }
  }
  report.done = done;
  report.wall_s = core::WallSeconds() - started;
  ledger_.Finish(*id, "finished");
  return report;
}

}  // namespace gf::orchestrator

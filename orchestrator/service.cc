#include <deque>
#include <map>

#include <spdlog/spdlog.h>

#include <core/clock.h>
#include <orchestrator/service.h>
#include <sim/scene_json.h>

namespace gf::orchestrator {

core::Result<ServiceReport> RunService(Fleet& fleet, Ledger& ledger, const std::atomic<bool>& stop,
                                       const std::function<void(const std::string&)>& progress) {
  auto id = ledger.BeginService("serve");
  if (!id.ok()) return id.status();
  fleet.SetExperiment(*id);
  ServiceReport report;
  report.experiment_id = *id;
  struct Queued {
    JobSpec job;
    JobOrderFields fields;
  };
  std::deque<Queued> pending;
  std::map<std::string, Queued> running;  // robot -> job
  double last_poll = 0.0;
  while (!stop) {
    if (core::WallSeconds() - last_poll >= 0.5) {
      last_poll = core::WallSeconds();
      std::vector<JobSpec> jobs;
      std::vector<JobOrderFields> fields;
      if (core::Status s = ledger.TakeSubmissions(jobs, fields); !s.ok())
        spdlog::error("{}", s.message());
      for (size_t i = 0; i < jobs.size(); ++i) {
        progress("queued " + jobs[i].id);
        pending.push_back({jobs[i], fields[i]});
      }
    }
    for (const std::string& robot : fleet.IdleWorkers()) {
      if (pending.empty()) break;
      if (running.count(robot) != 0) continue;
      Queued q = pending.front();
      sim::SceneParse scene = sim::ParseSceneJson(q.job.scene_json);
      pending.pop_front();
      if (!scene.scene) {
        spdlog::error("submission {} has an invalid scene", q.job.id);
        continue;
      }
      JobOrder order{q.job.id,
                     *scene.scene,
                     q.job.scene_json,
                     q.fields.planner,
                     q.fields.guidance,
                     q.fields.budget_clock,
                     q.fields.time_limit_s,
                     q.fields.push_time_limit_s,
                     q.job.seed,
                     0};
      if (!fleet.Assign(order, robot).ok()) {
        pending.push_front(q);
        continue;
      }
      ++q.job.attempts;
      q.job.status = "running";
      ledger.MarkRunning(q.job, robot);
      progress("started " + q.job.id + " on " + robot);
      running[robot] = q;
    }
    const auto event = fleet.NextEvent(0.25);
    if (!event) continue;
    if (const auto* finished = std::get_if<JobFinished>(&*event)) {
      auto it = running.find(finished->robot_id);
      if (it == running.end() || it->second.job.id != finished->job_id) continue;
      const bool by_operator = it->second.fields.guidance == "operator";
      ledger.MarkDone(
          it->second.job, finished->robot_id, finished->result_json,
          by_operator ? std::optional<double>(finished->operator_time_s) : std::nullopt);
      ++report.done;
      progress("finished " + finished->job_id + " on " + finished->robot_id);
      running.erase(it);
    } else if (const auto* lost = std::get_if<WorkerLost>(&*event)) {
      auto it = running.find(lost->robot_id);
      if (it == running.end()) continue;
      Queued q = it->second;
      q.job.status = "pending";
      ledger.MarkInterrupted(q.job, lost->robot_id, "worker " + lost->robot_id + " lost");
      ++report.interrupted;
      pending.push_front(q);
      running.erase(it);
      progress("worker " + lost->robot_id + " lost while running " + q.job.id +
               "; it will run again");
    }
  }
  for (auto& [robot, q] : running) {
    fleet.Cancel(q.job.id, robot, "the service is stopping");
    q.job.status = "interrupted";
    ledger.MarkInterrupted(q.job, robot, "the service was stopped");
    ++report.interrupted;
  }
  ledger.Finish(*id, "stopped");
  return report;
}

}  // namespace gf::orchestrator

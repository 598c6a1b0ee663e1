
#include <spdlog/spdlog.h>

#include <core/clock.h>
#include <orchestrator/dispatcher.h>
#include <orchestrator/service.h>
#include <sim/scene_json.h>

namespace gf::orchestrator {

core::Result<ServiceReport> RunService(Fleet& fleet, Ledger& ledger, const std::atomic<bool>& stop,
                                       const std::function<void(const std::string&)>& progress,
                                       const ServedJobOptions& overlap) {
  auto id = ledger.BeginService("serve");
  if (!id.ok()) return id.status();
  fleet.SetExperiment(*id);
  ServiceReport report;
  report.experiment_id = *id;
  Dispatcher dispatcher(fleet, ledger, /*rerun_on_loss=*/true, progress);
  double last_poll = 0.0;
  while (!stop) {
    if (core::WallSeconds() - last_poll >= 0.5) {
      last_poll = core::WallSeconds();
      const size_t wanted = fleet.IdleWorkers().size() + kJobsAhead;
      std::vector<JobSpec> jobs;
      std::vector<JobSettings> settings;
      if (core::Status s = ledger.TakeSubmissions(
              jobs, settings, wanted > dispatcher.pending() ? wanted - dispatcher.pending() : 0);
          !s.ok())
        spdlog::error("{}", s.message());
      for (size_t i = 0; i < jobs.size(); ++i) {
        sim::SceneParse scene = sim::ParseSceneJson(jobs[i].scene_json);
        if (!scene.scene) {
          spdlog::error("submission {} has an invalid scene", jobs[i].id);
          continue;
        }
        progress("queued " + jobs[i].id);
        settings[i].lookahead = settings[i].lookahead || overlap.lookahead;
        settings[i].speculate = settings[i].speculate || overlap.speculate;
        settings[i].suggest = settings[i].suggest || overlap.suggest;
        if (overlap.fallback_after_s > 0.0) settings[i].fallback_after_s = overlap.fallback_after_s;
        if (overlap.reach_first_s > 0.0) settings[i].reach_first_s = overlap.reach_first_s;
        if (overlap.execution) settings[i].execution = *overlap.execution;
        dispatcher.Add(
            {jobs[i], {jobs[i].id, *scene.scene, jobs[i].scene_json, settings[i], jobs[i].seed}});
      }
    }
    dispatcher.Step(0.25);
  }
  dispatcher.CancelAll("the service was stopped");
  report.done = dispatcher.done();
  report.interrupted = dispatcher.interrupted();
  ledger.Finish(*id, "stopped");
  return report;
}

}  // namespace gf::orchestrator

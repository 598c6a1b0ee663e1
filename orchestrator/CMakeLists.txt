# gf_orchestrator: the fleet - worker registry and liveliness, the job ledger, the experiment
# runner, routing requests into the operator queue, recording.
# orchestrator -> operator_queue, analytics, idl, sim (scenes), core; never worker.
find_package(tomlplusplus REQUIRED)
add_library(gf_orchestrator
  automatic_operator.cc
  dispatcher.cc
  experiment.cc
  jobs_file.cc
  experiment_runner.cc
  answer_check.cc
  fleet.cc
  ledger.cc
  live_view.cc
  robot_listing.cc
  cpu_caps.cc
  local_workers.cc
  scale_model.cc
  request_router.cc
  running_jobs.cc
  service.cc
  time_left.cc
  worker_registry.cc
)
target_link_libraries(gf_orchestrator
  PUBLIC gf_operator_queue gf_analytics gf_idl gf_sim gf_core
  PRIVATE gf_warnings tomlplusplus::tomlplusplus spdlog::spdlog nlohmann_json::nlohmann_json Threads::Threads)

# The orchestrator's Fleet and a robot's WorkerNode in one process over real DDS on loopback, with
# real planning: how a robot's work overlaps its operator's (look-ahead, speculation).
gf_add_test(NAME overlap_fleet_tests LABELS integration
  SOURCES overlap_fleet_test.cc ../worker/worker_scenes.cc
  LIBS gf_orchestrator gf_worker nlohmann_json::nlohmann_json)

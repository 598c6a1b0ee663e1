# The orchestrator's Fleet and a robot's WorkerNode in one process over real DDS on loopback, with
# real planning: how a robot's work overlaps its operator's (look-ahead, speculation).
gf_add_test(NAME overlap_fleet_tests LABELS integration
  SOURCES overlap_fleet_test.cc ../worker/worker_scenes.cc
  LIBS gf_orchestrator gf_worker nlohmann_json::nlohmann_json)

# A fleet across network namespaces, with loss and a cut link (scripts/netns-fleet.sh demo; root).
add_test(NAME fleet.NetnsFleetAcrossHosts
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/netns_fleet_test.sh $<TARGET_FILE:guidefleet>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(fleet.NetnsFleetAcrossHosts PROPERTIES LABELS integration TIMEOUT 500
                     SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

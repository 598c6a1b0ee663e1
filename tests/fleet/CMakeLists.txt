# The orchestrator's Fleet and a robot's WorkerNode in one process over real DDS on loopback, with
# real planning: how a robot's work overlaps its operator's (look-ahead, speculation).
gf_add_test(NAME overlap_fleet_tests LABELS integration
  SOURCES overlap_fleet_test.cc ../worker/worker_scenes.cc
  LIBS gf_orchestrator gf_worker nlohmann_json::nlohmann_json)

# A worker whose robot is halted and the Fleet over real DDS on loopback: a job given before the
# stop was heard is taken back and dropped (seconds).
gf_add_test(NAME halted_worker_tests LABELS integration
  SOURCES halted_worker_test.cc ../worker/worker_scenes.cc
  LIBS gf_orchestrator gf_worker nlohmann_json::nlohmann_json)

# Workers whose wall clocks are an hour ahead and an hour behind the orchestrator's (libfaketime),
# as real processes over DDS on loopback: a minute or two.
gf_add_test(NAME clock_skew_tests LABELS integration
  SOURCES clock_skew_test.cc
  LIBS gf_analytics)
add_dependencies(clock_skew_tests guidefleet)

# A fleet across network namespaces, with loss and a cut link (scripts/netns-fleet.sh demo; root).
add_test(NAME fleet.NetnsFleetAcrossHosts
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/netns_fleet_test.sh $<TARGET_FILE:guidefleet>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(fleet.NetnsFleetAcrossHosts PROPERTIES LABELS integration TIMEOUT 800
                     SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# tc netem's delay, jitter and loss in user space, for the demo on kernels without netem (this
# machine's): built where libnetfilter-queue is installed (scripts/setup.sh --tests).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(NETFILTER_QUEUE QUIET IMPORTED_TARGET libnetfilter_queue)
endif()
if(NETFILTER_QUEUE_FOUND)
  add_executable(gf-link-delay link_delay/link_delay.cc)
  target_link_libraries(gf-link-delay PRIVATE PkgConfig::NETFILTER_QUEUE CLI11::CLI11 gf_warnings)
else()
  message(STATUS "libnetfilter-queue not found: the netns demo's links are not delayed where the kernel has no netem")
endif()

gf_add_test(NAME orchestrator_tests LABELS unit
  SOURCES clock_offsets_test.cc dispatcher_test.cc experiment_test.cc fleet_test.cc jobs_file_test.cc
          ledger_test.cc
          robot_listing_test.cc
          time_left_test.cc scale_model_test.cc
  LIBS gf_orchestrator)

# Real processes: an orchestrator and its workers over DDS on loopback, recording to SQLite.
gf_add_test(NAME fleet_process_tests LABELS integration slow
  SOURCES fleet_process_test.cc
  LIBS gf_analytics gf_reports)
add_dependencies(fleet_process_tests guidefleet)

# `serve --allocator`: the restart on jemalloc, seen from /proc (real processes).
gf_add_test(NAME serve_allocator_tests LABELS integration
  SOURCES serve_allocator_test.cc)
add_dependencies(serve_allocator_tests guidefleet)
if(JEMALLOC_FOUND)
  target_compile_definitions(serve_allocator_tests PRIVATE GF_SERVE_RESTARTS_ON_JEMALLOC)
endif()

# SIGTERM in every phase of `run`, `serve` and `report`: a clean exit within seconds.
gf_add_test(NAME stop_tests LABELS integration
  SOURCES stop_test.cc
  LIBS gf_analytics)
add_dependencies(stop_tests guidefleet)

# guidefleet: the front door. Thin: parse options, wire the modules, run. It sits on top of every
# module, which is why it is its own folder rather than part of orchestrator/ (which must never
# include worker/, while `guidefleet plan` and `guidefleet worker` will).
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/cli/version.h @ONLY)
add_executable(guidefleet
  allocator_restart.cc
  bench_commands.cc
  capacity_command.cc
  fleet_commands.cc
  main.cc
  plan_command.cc
  queue_commands.cc
  report_command.cc
  robot_commands.cc
  run_options.cc
  scene_commands.cc
  security_commands.cc
  sim_commands.cc
  stop_signal.cc
  terminal_launch.cc
)
target_include_directories(guidefleet PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(guidefleet PRIVATE gf_terminal gf_security gf_capacity gf_reports gf_orchestrator gf_hardware gf_worker gf_analytics gf_idl gf_sim gf_core gf_warnings CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)
# Where `serve --allocator auto` finds jemalloc to restart on (cli/allocator_restart.h); none under
# a sanitizer (cmake/Dependencies.cmake looks for jemalloc only without one).
if(JEMALLOC_FOUND)
  target_compile_definitions(guidefleet PRIVATE
    GF_JEMALLOC_LIBRARY="${JEMALLOC_LIBDIR}/libjemalloc.so.2")
endif()
# The quick-start scripts and the tests expect build/guidefleet.
set_target_properties(guidefleet PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

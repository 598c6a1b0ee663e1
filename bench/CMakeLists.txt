# Benchmarks: programs that print figures; they assert nothing and are not part of the tests.
add_executable(bench_physics physics_bench.cc)
target_link_libraries(bench_physics PRIVATE gf_sim gf_warnings)
target_compile_definitions(bench_physics PRIVATE GUIDEFLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(bench_physics PROPERTIES OUTPUT_NAME physics)

add_executable(bench_report report_bench.cc)
target_link_libraries(bench_report PRIVATE gf_reports gf_analytics gf_warnings)
target_compile_definitions(bench_report PRIVATE GUIDEFLEET_BINARY="$<TARGET_FILE:guidefleet>")
set_target_properties(bench_report PROPERTIES OUTPUT_NAME report)
add_dependencies(bench_report guidefleet)

add_executable(bench_estop estop_bench.cc)
target_link_libraries(bench_estop PRIVATE gf_hardware gf_warnings spdlog::spdlog)
set_target_properties(bench_estop PROPERTIES OUTPUT_NAME estop)

add_executable(bench_wire wire_bench.cc)
target_link_libraries(bench_wire PRIVATE gf_idl gf_security gf_warnings spdlog::spdlog)
target_compile_definitions(bench_wire PRIVATE GUIDEFLEET_BINARY="$<TARGET_FILE:guidefleet>")
set_target_properties(bench_wire PROPERTIES OUTPUT_NAME wire)
add_dependencies(bench_wire guidefleet)

# fleet-load-robots: N robots' traffic on the real wire, driven by bench/fleet-load.
add_executable(bench_fleet_load_robots fleet_load/fleet_load_robots.cc fleet_load/load_robot.cc
                                       fleet_load/run_trace.cc)
target_link_libraries(bench_fleet_load_robots PRIVATE gf_idl gf_core gf_warnings CLI11::CLI11
                                              spdlog::spdlog nlohmann_json::nlohmann_json)
set_target_properties(bench_fleet_load_robots PROPERTIES OUTPUT_NAME fleet-load-robots)

# wire-instances: what a request leaves behind in memory once it is over (docs/benchmarks.md).
add_executable(bench_wire_instances wire_instances_bench.cc)
target_link_libraries(bench_wire_instances PRIVATE gf_idl gf_core gf_warnings spdlog::spdlog)
set_target_properties(bench_wire_instances PROPERTIES OUTPUT_NAME wire-instances)

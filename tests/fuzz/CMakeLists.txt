# Fuzz targets (clang's libFuzzer), built only with GUIDEFLEET_FUZZ=ON, in the sanitized build of
# scripts/run-sanitized-tests.sh. Each is a CTest test labelled "fuzz" that runs its kept
# regression cases, then fuzzes for GUIDEFLEET_FUZZ_SECONDS from the shipped files as seeds.
set(GUIDEFLEET_FUZZ_SECONDS 10 CACHE STRING "Seconds each fuzz target runs in the test suite")
function(gf_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS;SEEDS" ${ARGN})
  add_executable(${name}_fuzz ${name}_fuzz.cc)
  target_link_libraries(${name}_fuzz PRIVATE ${ARG_LIBS})
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${name}_fuzz>
                   ${GUIDEFLEET_FUZZ_SECONDS} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}
                   ${ARG_SEEDS})
  math(EXPR bound "${GUIDEFLEET_FUZZ_SECONDS} * 3 + 120")
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT ${bound})
endfunction()

set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
gf_add_fuzzer(scene_json LIBS gf_sim SEEDS ${PROJECT_SOURCE_DIR}/scenes)
gf_add_fuzzer(experiment_toml LIBS gf_orchestrator SEEDS ${PROJECT_SOURCE_DIR}/experiments)
gf_add_fuzzer(jobs_file LIBS gf_orchestrator SEEDS ${seeds}/jobs)
gf_add_fuzzer(operator_command LIBS gf_terminal SEEDS ${seeds}/commands)
gf_add_fuzzer(terminal_access LIBS gf_terminal)
gf_add_fuzzer(fleet_wire LIBS gf_orchestrator gf_sim gf_worker spdlog::spdlog)
gf_add_fuzzer(wire_documents LIBS gf_orchestrator gf_terminal gf_worker spdlog::spdlog
              SEEDS ${seeds}/documents)
add_custom_target(fuzzers DEPENDS scene_json_fuzz experiment_toml_fuzz jobs_file_fuzz
                                  operator_command_fuzz terminal_access_fuzz fleet_wire_fuzz
                                  wire_documents_fuzz)

include(GoogleTest)

# gf_add_test(NAME name LABELS labels... SOURCES files... LIBS libs...)
function(gf_add_test)
  cmake_parse_arguments(ARG "" "NAME" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} gf_warnings GTest::gtest_main GTest::gmock)
  target_compile_definitions(${ARG_NAME} PRIVATE
    GUIDEFLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GUIDEFLEET_BINARY="$<TARGET_FILE:guidefleet>")
  gtest_discover_tests(${ARG_NAME} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 30)
endfunction()

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(idl)
add_subdirectory(analytics)
add_subdirectory(operator_queue)
add_subdirectory(orchestrator)
add_subdirectory(worker)
add_subdirectory(hardware)
add_subdirectory(cli)
add_subdirectory(terminal)
add_subdirectory(reports)

add_test(NAME architecture.DependencyRules
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_dependencies.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture.DependencyRules PROPERTIES LABELS unit)

include(GoogleTest)

# Every test has a CTest TIMEOUT, so that no hang can eat CI's time: by default 60 s for a unit
# test, 300 s for an integration test and 900 s for a slow one (the longest label wins); TIMEOUT
# sets another bound for all the executable's tests.
function(gf_test_timeout out labels)
  set(seconds 60)
  if("integration" IN_LIST labels)
    set(seconds 300)
  endif()
  if("slow" IN_LIST labels)
    set(seconds 900)
  endif()
  set(${out} ${seconds} PARENT_SCOPE)
endfunction()

# gf_add_test(NAME name LABELS labels... SOURCES files... LIBS libs... [TIMEOUT seconds])
function(gf_add_test)
  cmake_parse_arguments(ARG "" "NAME;TIMEOUT" "LABELS;SOURCES;LIBS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    gf_test_timeout(ARG_TIMEOUT "${ARG_LABELS}")
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} gf_warnings GTest::gtest_main GTest::gmock)
  target_compile_definitions(${ARG_NAME} PRIVATE
    GUIDEFLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GUIDEFLEET_BINARY="$<TARGET_FILE:guidefleet>")
  gtest_discover_tests(${ARG_NAME} PROPERTIES TIMEOUT ${ARG_TIMEOUT} DISCOVERY_TIMEOUT 30)
  # The labels go on in a CTest include of their own, read after the discovered tests: passed
  # through gtest_discover_tests, a list ("integration;slow") is split into a label and a stray
  # property name.
  set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${ARG_NAME}_labels.cmake)
  file(WRITE ${labels_file}
       "if(DEFINED ${ARG_NAME}_TESTS)\n"
       "  set_tests_properties(\${${ARG_NAME}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\")\n"
       "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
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
add_subdirectory(capacity)
add_subdirectory(security)
add_subdirectory(fleet)

add_test(NAME architecture.DependencyRules
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_dependencies.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture.DependencyRules PROPERTIES LABELS unit TIMEOUT 60)

# Formatting (.clang-format, Debian's clang-format 14) of every module, benchmark and test file.
add_test(NAME architecture.Format
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture.Format PROPERTIES LABELS unit TIMEOUT 120)

# clang-tidy (.clang-tidy, Debian's clang-tidy 14) over the project's non-test sources, through
# this build's compile_commands.json; see check_tidy.sh for what it covers and what it costs.
add_test(NAME architecture.ClangTidy
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_tidy.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR})
set_tests_properties(architecture.ClangTidy PROPERTIES LABELS unit TIMEOUT 600)

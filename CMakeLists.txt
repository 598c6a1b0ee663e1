cmake_minimum_required(VERSION 3.25)
# C is enabled because idlc (Cyclone DDS) emits C sources for the wire contract.
project(guidefleet VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GUIDEFLEET_WERROR "Treat compiler warnings as errors" ON)
option(GUIDEFLEET_BUILD_TESTS "Build the test suite" ON)
# A separate build with sanitizers (scripts/run-sanitized-tests.sh): "address,undefined" or
# "thread", on every target; GUIDEFLEET_FUZZ adds the libFuzzer targets (clang only).
set(GUIDEFLEET_SANITIZE "" CACHE STRING "Sanitizers for every target (address,undefined | thread)")
option(GUIDEFLEET_FUZZ "Build the fuzz targets (clang's libFuzzer)" OFF)
if(GUIDEFLEET_SANITIZE)
  add_compile_options(-fsanitize=${GUIDEFLEET_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${GUIDEFLEET_SANITIZE})
endif()
if(GUIDEFLEET_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GUIDEFLEET_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Warnings)
include(Dependencies)
include(EmbedScenes)

# Every module library is named gf_<module> and exposes headers as <module/file.h>.
# Dependencies point one way: core <- sim <- worker <- hardware, core <- idl,
# core <- operator_queue <- orchestrator, core <- analytics; cli sits on top of everything.
add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(idl)
add_subdirectory(worker)
add_subdirectory(hardware)
add_subdirectory(operator_queue)
add_subdirectory(analytics)
add_subdirectory(orchestrator)
add_subdirectory(reports)
add_subdirectory(capacity)
add_subdirectory(security)
add_subdirectory(terminal)
add_subdirectory(cli)
add_subdirectory(bench)

if(GUIDEFLEET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(GUIDEFLEET_FUZZ)
    add_subdirectory(tests/fuzz)
  endif()
endif()

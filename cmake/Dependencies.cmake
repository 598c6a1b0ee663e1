# Every dependency comes from Debian 12 packages; scripts/setup.sh installs them.
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0 cairo)
if(GUIDEFLEET_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
# jemalloc, the allocator a large fleet's `guidefleet serve` runs with, preloaded (docs/deployment.md:
# at 1000 robots glibc's per-thread arenas kept growing with memory freed in pieces), and which
# heap_usage_jemalloc_tests links. Not linked into guidefleet itself: libfaketime, which runs the
# workers of the clock-skew test, cannot start under it. Not under a sanitizer, whose allocator
# replaces every other.
if(NOT GUIDEFLEET_SANITIZE AND NOT GUIDEFLEET_FUZZ)
  pkg_check_modules(JEMALLOC REQUIRED IMPORTED_TARGET jemalloc)
endif()

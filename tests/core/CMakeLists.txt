gf_add_test(NAME core_tests LABELS unit
  SOURCES geometry2d_test.cc heap_usage_test.cc pose2_test.cc random_test.cc robot_geometry_test.cc scene_test.cc
          statistics_test.cc refusal_counts_test.cc catch_all_test.cc plain_text_test.cc
          natural_order_test.cc clock_test.cc
  LIBS gf_core)
# The same heap test in a process whose allocator is jemalloc, as guidefleet's is.
if(TARGET PkgConfig::JEMALLOC)
  gf_add_test(NAME heap_usage_jemalloc_tests LABELS unit SOURCES heap_usage_test.cc
    LIBS gf_core PkgConfig::JEMALLOC)
  target_compile_definitions(heap_usage_jemalloc_tests PRIVATE GF_EXPECTED_ALLOCATOR="jemalloc")
endif()

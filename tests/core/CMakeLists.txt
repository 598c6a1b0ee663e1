gf_add_test(NAME core_tests LABELS unit
  SOURCES geometry2d_test.cc heap_usage_test.cc pose2_test.cc random_test.cc robot_geometry_test.cc scene_test.cc
          statistics_test.cc refusal_counts_test.cc
  LIBS gf_core)

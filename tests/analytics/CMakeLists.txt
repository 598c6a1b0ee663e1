gf_add_test(NAME analytics_tests LABELS unit
  SOURCES database_test.cc stores_test.cc
  LIBS gf_analytics)

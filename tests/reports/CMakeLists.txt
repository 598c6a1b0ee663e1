gf_add_test(NAME reports_tests LABELS unit
  SOURCES report_test.cc
  LIBS gf_reports)

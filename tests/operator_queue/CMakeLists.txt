gf_add_test(NAME operator_queue_tests LABELS unit
  SOURCES operator_queue_test.cc policy_test.cc
  LIBS gf_operator_queue)

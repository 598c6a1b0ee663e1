gf_add_test(NAME capacity_tests LABELS unit
  SOURCES workload_test.cc fleet_simulation_test.cc capacity_plan_test.cc validation_test.cc
  LIBS gf_capacity)

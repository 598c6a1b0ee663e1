gf_add_test(NAME worker_tests LABELS unit
  SOURCES
    approach_states_test.cc
    corridor_test.cc
    guidance_test.cc
    lookahead_test.cc
    observation_json_test.cc
    worker_scenes.cc
  LIBS gf_worker)

# Real planning with OMPL over MuJoCo: seconds per test.
gf_add_test(NAME worker_planning_tests LABELS integration
  SOURCES
    grtc_test.cc
    kinodynamic_planner_test.cc
    worker_scenes.cc
  LIBS gf_worker)

gf_add_test(NAME sim_tests LABELS unit
  SOURCES
    builtin_scenes_test.cc
    mjcf_test.cc
    scene_fuzz_test.cc
    ../support/scene_mutator.cc
    scene_files_test.cc
    scene_generator_test.cc
    scene_json_test.cc
    scene_render_test.cc
    test_scenes.cc
    world_test.cc
  LIBS gf_sim nlohmann_json::nlohmann_json)

# Minutes of physics at the authors' 1 ms timestep: kept apart from the fast unit tests.
gf_add_test(NAME sim_fidelity_tests LABELS integration slow
  SOURCES fidelity_test.cc test_scenes.cc
  LIBS gf_sim)

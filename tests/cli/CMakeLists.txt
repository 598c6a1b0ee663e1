gf_add_test(NAME cli_tests LABELS integration
  SOURCES cli_test.cc ../support/scene_mutator.cc
  LIBS gf_core nlohmann_json::nlohmann_json)
add_dependencies(cli_tests guidefleet)

# gf_sim: scene files, the randomizer, rendering, MJCF generation and the MuJoCo World.
# The only module that calls MuJoCo.
find_package(fmt REQUIRED)
# Natural order: paper-s1 ... paper-s10, then hard-01 ... hard-20.
set(GF_BUILTIN_SCENES)
foreach(i RANGE 1 10)
  list(APPEND GF_BUILTIN_SCENES ${PROJECT_SOURCE_DIR}/scenes/paper/paper-s${i}.json)
endforeach()
foreach(i RANGE 1 20)
  string(LENGTH "${i}" digits)
  if(digits EQUAL 1)
    set(i "0${i}")
  endif()
  list(APPEND GF_BUILTIN_SCENES ${PROJECT_SOURCE_DIR}/scenes/hard/hard-${i}.json)
endforeach()
gf_embed_scenes(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenes_data.cc FILES ${GF_BUILTIN_SCENES})

add_library(gf_sim
  builtin_scenes.cc
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenes_data.cc
  fidelity.cc
  mjcf.cc
  mujoco_log.cc
  physics_settings.cc
  png_export.cc
  push_cases.cc
  scene_generator.cc
  scene_check.cc
  scene_files.cc
  scene_json.cc
  scene_render.cc
  world.cc
  world_model.cc
)
target_link_libraries(gf_sim
  PUBLIC gf_core
  PRIVATE gf_warnings mujoco::mujoco spdlog::spdlog fmt::fmt nlohmann_json::nlohmann_json PkgConfig::RSVG)

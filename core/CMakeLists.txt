# gf_core: value types every module shares. Depends on Eigen only, and on Boost.Math's header-only
# distributions (Student's t quantile in statistics.cc).
find_package(Boost 1.74 REQUIRED)
add_library(gf_core
  chart_style.cc
  check.cc
  clock.cc
  format.cc
  geometry2d.cc
  heap_usage.cc
  high_level_action.cc
  natural_order.cc
  plain_text.cc
  pose2.cc
  random.cc
  replace_file.cc
  robot_geometry.cc
  scene.cc
  statistics.cc
)
target_include_directories(gf_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gf_core PUBLIC Eigen3::Eigen PRIVATE Boost::headers gf_warnings)

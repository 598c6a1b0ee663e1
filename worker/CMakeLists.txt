# gf_worker: one robot's brain. planning/ wraps OMPL (the only code that sees OMPL types);
# geometry/ is the planar geometry of reaching and pushing (corridors, approaching states);
# guidance/ the sources of high-level actions; grtc/ is Guided-RTC (Algorithm 1) on top of them.
# worker -> sim, idl, core.
find_package(ompl REQUIRED)
find_package(fmt REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS serialization filesystem system)
add_library(gf_ompl INTERFACE)
target_include_directories(gf_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(gf_ompl INTERFACE ${OMPL_LIBRARIES} Boost::serialization Boost::filesystem)

add_library(gf_worker
  geometry/approach_states.cc
  geometry/corridor.cc
  grtc/sim_robot.cc
  grtc/grtc.cc
  grtc/run_result_json.cc
  grtc/speculative_reach.cc
  guidance/corridor_clearing.cc
  guidance/guidance_factory.cc
  guidance/heuristic_guidance.cc
  guidance/lookahead.cc
  guidance/namo_guidance.cc
  guidance/observation_json.cc
  guidance/remote_guidance.cc
  guidance/scripted_guidance.cc
  guidance/synthetic_operator.cc
  node/worker_node.cc
  planning/kinodynamic_planner.cc
  planning/ompl_goals.cc
  planning/planning_problem.cc
  planning/world_state_space.cc
)
target_link_libraries(gf_worker
  PUBLIC gf_sim gf_idl gf_core
  PRIVATE gf_warnings gf_ompl nlohmann_json::nlohmann_json spdlog::spdlog fmt::fmt Threads::Threads)
target_compile_definitions(gf_worker PRIVATE GUIDEFLEET_VERSION="${PROJECT_VERSION}")

# The wire-compatibility test with a second DDS vendor (issue 14, section 4): a ROS 2 robot behind
# eProsima Fast DDS (ros2-fastdds-relay), driven by a guidefleet worker over Cyclone DDS. Built
# only where Fast DDS is installed (Debian's libfastrtps-dev; scripts/setup.sh --tests installs it).
find_package(fastrtps QUIET)
if(NOT fastrtps_FOUND)
  message(STATUS "Fast DDS (libfastrtps-dev) not found: the Fast DDS peer test is not built")
  return()
endif()
message(STATUS "Fast DDS ${fastrtps_VERSION}: building the Fast DDS peer test")

add_executable(ros2-fastdds-relay relay_main.cc relay.cc loopback_participant.cc)
target_link_libraries(ros2-fastdds-relay PRIVATE fastrtps fastcdr CLI11::CLI11 gf_warnings)
# For hardware/topics.h (header only: the ROS 2 namespace rule); nothing of ours is linked.
target_include_directories(ros2-fastdds-relay PRIVATE ${PROJECT_SOURCE_DIR})

gf_add_test(NAME fastdds_peer_tests LABELS integration slow
  SOURCES fastdds_peer_test.cc
  LIBS gf_analytics gf_idl nlohmann_json::nlohmann_json)
target_compile_definitions(fastdds_peer_tests PRIVATE
  FASTDDS_RELAY_BINARY="$<TARGET_FILE:ros2-fastdds-relay>")
add_dependencies(fastdds_peer_tests guidefleet ros2-fastdds-relay)

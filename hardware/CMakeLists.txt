# gf_hardware: real robots over ROS 2-compatible DDS topics (docs/hardware.md): the ros2 backend
# (Ros2Link, Ros2Robot), motion capture, execution monitoring, and the hardware twin that stands
# in for a robot and its motion capture. hardware -> worker, sim, idl, core.
find_package(fmt REQUIRED)
add_library(gf_hardware
  execution_monitor.cc
  motion_capture.cc
  ros2_link.cc
  ros2_robot.cc
  ros_access.cc
  twin.cc
)
target_link_libraries(gf_hardware
  PUBLIC gf_worker gf_sim gf_idl gf_core
  PRIVATE gf_warnings spdlog::spdlog fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)

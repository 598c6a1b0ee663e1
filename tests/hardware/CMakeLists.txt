# Pure logic: motion-capture freshness and the execution monitor's rules.
gf_add_test(NAME hardware_tests LABELS unit
  SOURCES
    execution_monitor_test.cc
    motion_capture_test.cc
  LIBS gf_hardware)

# The ros2 backend against the hardware twin over Cyclone DDS on loopback, in one process: real
# MuJoCo in real time, so seconds per test.
gf_add_test(NAME hardware_twin_tests LABELS integration
  SOURCES
    ros2_robot_test.cc
    twin_test.cc
  LIBS gf_hardware)

# Real processes: twins, ros2 workers and the orchestrator over DDS on loopback. A real robot's
# execution takes real time: about a minute per experiment.
gf_add_test(NAME hardware_process_tests LABELS integration slow
  SOURCES hardware_process_test.cc
  LIBS gf_analytics gf_idl gf_terminal nlohmann_json::nlohmann_json)
add_dependencies(hardware_process_tests guidefleet)

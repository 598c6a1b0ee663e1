# Pure logic: motion-capture freshness, the execution monitor's rules, who may use which topic.
gf_add_test(NAME hardware_tests LABELS unit
  SOURCES
    execution_monitor_test.cc
    motion_capture_test.cc
    ros_access_test.cc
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

# A real robot's fault (stale motion capture) on the operator terminal in headless Chromium.
add_test(NAME hardware.FaultBrowserTest
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fault_browser_test.py
                 $<TARGET_FILE:guidefleet> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
set_tests_properties(hardware.FaultBrowserTest PROPERTIES LABELS "integration;browser" TIMEOUT 300)
add_subdirectory(fastdds)

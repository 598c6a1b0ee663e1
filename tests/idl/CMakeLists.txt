# A helper process for the transport tests: joins the domain as a worker and waits to be killed.
add_executable(bus_peer bus_peer.cc)
target_link_libraries(bus_peer PRIVATE gf_idl gf_warnings)

gf_add_test(NAME idl_tests LABELS integration
  SOURCES transport_test.cc robot_group_test.cc
  LIBS gf_idl)
target_compile_definitions(idl_tests PRIVATE GUIDEFLEET_BUS_PEER="$<TARGET_FILE:bus_peer>")
add_dependencies(idl_tests bus_peer)

# DDS Security over loopback: a secured orchestrator, and robots and impostors in processes.
gf_add_test(NAME idl_secure_wire_tests LABELS integration
  SOURCES secure_wire_test.cc
  LIBS gf_idl gf_security)
target_compile_definitions(idl_secure_wire_tests PRIVATE GUIDEFLEET_BUS_PEER="$<TARGET_FILE:bus_peer>"
  GUIDEFLEET_BINARY="$<TARGET_FILE:guidefleet>")
add_dependencies(idl_secure_wire_tests bus_peer guidefleet)

# The ROS 2 wire format, byte for byte, against Cyclone DDS's raw serialized-data API.
find_package(CycloneDDS REQUIRED)
gf_add_test(NAME idl_ros2_tests LABELS integration
  SOURCES ros2_test.cc wire_names_test.cc forged_writer_test.cc
  LIBS gf_idl gf_idl_types_c CycloneDDS::ddsc)

# What every received message must satisfy: pure logic, no DDS.
gf_add_test(NAME idl_unit_tests LABELS unit
  SOURCES message_checks_test.cc written_requests_test.cc
  LIBS gf_idl)

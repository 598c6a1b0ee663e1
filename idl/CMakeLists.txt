# gf_idl: the wire contract (guidefleet.idl, compiled by Cyclone DDS's idlc) and the transport
# wrappers. The only code that includes dds/dds.h. idl -> core.
find_package(CycloneDDS REQUIRED)
idlc_generate(TARGET gf_idl_types FILES guidefleet.idl ros2_messages.idl WARNINGS no-implicit-extensibility)
# idlc_generate makes an INTERFACE library whose sources every consumer would compile again: take
# its generated sources and headers into one static library instead, compiled once.
get_target_property(GF_IDL_SOURCES gf_idl_types INTERFACE_SOURCES)
get_target_property(GF_IDL_INCLUDES gf_idl_types INTERFACE_INCLUDE_DIRECTORIES)
add_library(gf_idl_types_c STATIC ${GF_IDL_SOURCES})
add_dependencies(gf_idl_types_c gf_idl_types_generate)
target_include_directories(gf_idl_types_c PUBLIC ${GF_IDL_INCLUDES})
target_link_libraries(gf_idl_types_c PUBLIC CycloneDDS::ddsc)

add_library(gf_idl
  domain.cc
  wire_roles.cc
  writer_partitions.cc
  ros2.cc
  dds_bus.cc
  dds_robot_group.cc
  message_checks.cc
)
target_link_libraries(gf_idl
  PUBLIC gf_core
  PRIVATE gf_warnings gf_idl_types_c CycloneDDS::ddsc spdlog::spdlog Threads::Threads)

# Cyclone DDS's security plugins: Debian ships them in a folder of their own, outside the loader's
# search path, so the participants name them by full path (idl/domain.cc).
find_file(GUIDEFLEET_DDS_SECURITY_AUTH libdds_security_auth.so
  PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}
        /usr/local/lib /usr/lib
  NO_DEFAULT_PATH)
if(GUIDEFLEET_DDS_SECURITY_AUTH)
  get_filename_component(GUIDEFLEET_DDS_SECURITY_PLUGINS "${GUIDEFLEET_DDS_SECURITY_AUTH}" DIRECTORY)
else()
  message(WARNING "Cyclone DDS security plugins not found: --security will refuse to start")
  set(GUIDEFLEET_DDS_SECURITY_PLUGINS "")
endif()
set_property(SOURCE domain.cc APPEND PROPERTY COMPILE_DEFINITIONS
  GUIDEFLEET_DDS_SECURITY_PLUGINS="${GUIDEFLEET_DDS_SECURITY_PLUGINS}")

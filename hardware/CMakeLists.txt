# gf_hardware: real robots over ROS 2-compatible DDS topics, motion capture, execution
# monitoring and the hardware twin. Filled by the real-robot issue: hardware -> worker, sim, idl.
add_library(gf_hardware INTERFACE)
target_link_libraries(gf_hardware INTERFACE gf_worker gf_sim gf_idl gf_core)

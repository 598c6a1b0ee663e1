# gf_operator_queue: the prioritized operator queue as pure logic, and (a separate target on top
# of it) the terminal's server and page. Filled by the operator-queue issue: operator_queue -> core.
add_library(gf_operator_queue INTERFACE)
target_link_libraries(gf_operator_queue INTERFACE gf_core)

# gf_operator_queue: the prioritized operator queue as pure logic (time passed in, no threads, no
# I/O); the operator terminal's server and page will be a separate target on top of it.
# operator_queue -> core.
add_library(gf_operator_queue
  operator_queue.cc
)
target_link_libraries(gf_operator_queue PUBLIC gf_core PRIVATE gf_warnings)

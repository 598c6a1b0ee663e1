# gf_operator_queue: the prioritized operator queue as pure logic (time passed in, no threads, no
# I/O), with its priority policies; the operator terminal (terminal/) serves it.
# operator_queue -> core (and fmt, for text).
find_package(fmt REQUIRED)
add_library(gf_operator_queue
  operator_queue.cc
  policy.cc
  request.cc
)
target_link_libraries(gf_operator_queue PUBLIC gf_core PRIVATE gf_warnings fmt::fmt)

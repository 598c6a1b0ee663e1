# gf_capacity: capacity planning (docs/capacity.md): a discrete-event simulation of robots and
# operators that drives the real operator queue on a virtual clock, with workloads drawn from
# recorded runs (or a stated model), the operators a fleet needs, and its validation against
# measured runs. capacity -> operator_queue, analytics, core.
find_package(fmt REQUIRED)
add_library(gf_capacity
  capacity_html.cc
  capacity_plan.cc
  capacity_text.cc
  fleet_simulation.cc
  validation.cc
  workload.cc
)
target_link_libraries(gf_capacity
  PUBLIC gf_operator_queue gf_analytics gf_core
  PRIVATE gf_warnings fmt::fmt)

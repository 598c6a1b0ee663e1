# gf_worker: one robot's brain (planning/ over OMPL, grtc/, guidance/, the robot-backend
# interface, the worker node). Filled by the planning issue; the dependency direction is fixed
# now: worker -> sim, idl, core.
add_library(gf_worker INTERFACE)
target_link_libraries(gf_worker INTERFACE gf_sim gf_idl gf_core)

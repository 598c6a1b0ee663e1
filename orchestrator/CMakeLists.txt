# gf_orchestrator: the fleet - worker registry and liveliness, the job ledger, the experiment
# runner, routing requests into the operator queue. Filled by the fleet issue:
# orchestrator -> operator_queue, analytics, idl, sim (scenes), core; never worker.
add_library(gf_orchestrator INTERFACE)
target_link_libraries(gf_orchestrator INTERFACE gf_operator_queue gf_analytics gf_idl gf_sim gf_core)

# gf_idl: the wire contract (*.idl) and its transport wrappers; the only code that includes
# dds/dds.h. Filled by the fleet issue; until then an interface library fixing the dependency
# direction (idl -> core).
add_library(gf_idl INTERFACE)
target_link_libraries(gf_idl INTERFACE gf_core)

# gf_analytics: the SQLite schema and recorder (the only code that touches SQLite), reports,
# statistics and plots. Filled by the fleet and reports issues: analytics -> core.
add_library(gf_analytics INTERFACE)
target_link_libraries(gf_analytics INTERFACE gf_core)

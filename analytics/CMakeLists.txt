# gf_analytics: the SQLite schema and recorder (the only code that touches SQLite), reports and
# statistics. analytics -> core.
find_package(SQLite3 REQUIRED)
gf_embed_text(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/schema_sql.cc HEADER analytics/schema.h
              NAMESPACE gf::analytics SYMBOL kSchemaSql FILE ${CMAKE_CURRENT_SOURCE_DIR}/schema.sql)
add_library(gf_analytics
  database.cc
  job_store.cc
  recorder.cc
  run_reader.cc
  sqlite_fleet_log.cc
  ${CMAKE_CURRENT_BINARY_DIR}/schema_sql.cc
)
target_link_libraries(gf_analytics
  PUBLIC gf_core
  PRIVATE gf_warnings SQLite::SQLite3 spdlog::spdlog Threads::Threads)

// The database schema (schema.sql, compiled in; docs/schema.md).
#pragma once

namespace gf::analytics {
extern const char* const kSchemaSql;
}  // namespace gf::analytics

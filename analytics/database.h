// Database: the fleet's SQLite file (docs/schema.md). Opening creates or upgrades the schema, in
// WAL mode so that readers (reports, `sqlite3`) never block the recorder. The only code that
// touches SQLite is in analytics/.
//
// A Database is one connection; it is not thread-safe (give each thread its own, or use the
// Recorder, which owns one on its own thread). Statements are prepared per call; values are bound,
// never pasted into SQL.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <core/status.h>

struct sqlite3;

namespace gf::analytics {

inline constexpr int kSchemaVersion = 6;

using Value = std::variant<std::nullptr_t, int64_t, double, std::string>;
using Row = std::vector<Value>;

class Database {
 public:
  static core::Result<std::unique_ptr<Database>> Open(const std::filesystem::path& path);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  // Runs one statement with `args` bound to its ?s.
  core::Status Execute(const std::string& sql, const Row& args = {});
  // Runs a query and returns every row.
  core::Result<std::vector<Row>> Query(const std::string& sql, const Row& args = {});
  core::Status Begin();
  core::Status Commit();
  int64_t LastInsertId() const;

  // "ok" when PRAGMA integrity_check finds nothing wrong.
  std::string IntegrityCheck();

 private:
  explicit Database(sqlite3* db) : db_(db) {}
  sqlite3* db_;
};

// Typed access to a query result's cells (null reads as 0 / empty).
int64_t AsInt(const Value& v);
double AsDouble(const Value& v);
std::string AsText(const Value& v);

}  // namespace gf::analytics

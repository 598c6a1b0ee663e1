#include <string>
#include <vector>

#include <sqlite3.h>

#include <analytics/database.h>
#include <analytics/schema.h>

namespace gf::analytics {
namespace {

core::Status Bind(sqlite3_stmt* stmt, const Row& args) {
  for (size_t i = 0; i < args.size(); ++i) {
    const int at = static_cast<int>(i + 1);
    int rc = SQLITE_OK;
    if (std::holds_alternative<std::nullptr_t>(args[i])) {
      rc = sqlite3_bind_null(stmt, at);
    } else if (const auto* n = std::get_if<int64_t>(&args[i])) {
      rc = sqlite3_bind_int64(stmt, at, *n);
    } else if (const auto* d = std::get_if<double>(&args[i])) {
      rc = sqlite3_bind_double(stmt, at, *d);
    } else {
      const std::string& s = std::get<std::string>(args[i]);
      rc = sqlite3_bind_text(stmt, at, s.c_str(), static_cast<int>(s.size()), SQLITE_TRANSIENT);
    }
    if (rc != SQLITE_OK)
      return core::Status::Error("SQLite: cannot bind argument " + std::to_string(at));
  }
  return core::Status::Ok();
}

}  // namespace

core::Result<std::unique_ptr<Database>> Database::Open(const std::filesystem::path& path) {
  sqlite3* raw = nullptr;
  const int rc =
      sqlite3_open_v2(path.c_str(), &raw,
                      SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    const std::string why = raw ? sqlite3_errmsg(raw) : sqlite3_errstr(rc);
    sqlite3_close(raw);
    return core::Status::Error(path.string() + ": cannot open the database: " + why);
  }
  std::unique_ptr<Database> db(new Database(raw));
  sqlite3_busy_timeout(raw, 5000);
  for (const char* pragma :
       {"PRAGMA journal_mode=WAL", "PRAGMA synchronous=NORMAL", "PRAGMA foreign_keys=ON"}) {
    if (auto r = db->Query(pragma); !r.ok())
      return core::Status::Error(path.string() + ": " + r.message());
  }
  auto version = db->Query("SELECT value FROM meta WHERE key = 'schema_version'");
  if (version.ok() && !version->empty()) {
    std::string found = AsText((*version)[0][0]);
    // Each step upgrades one version to the next; older databases run every step after theirs.
    struct Upgrade {
      const char* from;
      const char* to;
      std::vector<const char*> statements;
    };
    const std::vector<Upgrade> upgrades = {
        {"1", "2", {"ALTER TABLE guidance_requests ADD COLUMN drawn_ns INTEGER"}},
        {"2",
         "3",
         {"ALTER TABLE conditions ADD COLUMN physics TEXT NOT NULL DEFAULT 'fast'",
          "ALTER TABLE submissions ADD COLUMN physics TEXT NOT NULL DEFAULT 'fast'"}},
        {"3", "4", {"ALTER TABLE workers ADD COLUMN clock_offset_s REAL"}},
        {"4",
         "5",
         {"CREATE INDEX IF NOT EXISTS submissions_queued ON submissions (id) "
          "WHERE status = 'queued'"}},
        {"5",
         "6",
         {"CREATE TABLE IF NOT EXISTS unanswered_claims (id INTEGER PRIMARY KEY, request_id TEXT "
          "NOT NULL, operator_id TEXT NOT NULL, claimed_ns INTEGER NOT NULL, released_ns INTEGER "
          "NOT NULL, why TEXT NOT NULL)",
          "CREATE INDEX IF NOT EXISTS unanswered_claims_by_request ON unanswered_claims "
          "(request_id)"}},
    };
    for (const Upgrade& upgrade : upgrades) {
      if (found != upgrade.from) continue;
      for (const char* statement : upgrade.statements) {
        if (auto s = db->Execute(statement); !s.ok()) {
          return core::Status::Error(path.string() + ": cannot upgrade the schema: " + s.message());
        }
      }
      if (auto s = db->Execute("UPDATE meta SET value = ? WHERE key = 'schema_version'",
                               {std::string(upgrade.to)});
          !s.ok()) {
        return s;
      }
      found = upgrade.to;
    }
    if (found != std::to_string(kSchemaVersion)) {
      return core::Status::Error(path.string() + ": schema version " + found +
                                 "; this guidefleet reads version " +
                                 std::to_string(kSchemaVersion));
    }
    return db;
  }
  char* error = nullptr;
  if (sqlite3_exec(raw, kSchemaSql, nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string why = error ? error : "unknown error";
    sqlite3_free(error);
    return core::Status::Error(path.string() + ": cannot create the schema: " + why);
  }
  if (auto s = db->Execute("INSERT OR REPLACE INTO meta (key, value) VALUES ('schema_version', ?)",
                           {std::to_string(kSchemaVersion)});
      !s.ok()) {
    return s;
  }
  return db;
}

Database::~Database() { sqlite3_close(db_); }

core::Status Database::Execute(const std::string& sql, const Row& args) {
  auto rows = Query(sql, args);
  return rows.ok() ? core::Status::Ok() : rows.status();
}

core::Result<std::vector<Row>> Database::Query(const std::string& sql, const Row& args) {
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db_, sql.c_str(), static_cast<int>(sql.size()), &stmt, nullptr) !=
      SQLITE_OK) {
    return core::Status::Error(std::string("SQLite: ") + sqlite3_errmsg(db_) + " in: " + sql);
  }
  if (core::Status bound = Bind(stmt, args); !bound.ok()) {
    sqlite3_finalize(stmt);
    return bound;
  }
  std::vector<Row> rows;
  while (true) {
    const int rc = sqlite3_step(stmt);
    if (rc == SQLITE_DONE) break;
    if (rc != SQLITE_ROW) {
      const std::string why = sqlite3_errmsg(db_);
      sqlite3_finalize(stmt);
      return core::Status::Error("SQLite: " + why + " in: " + sql);
    }
    Row row;
    for (int c = 0; c < sqlite3_column_count(stmt); ++c) {
      switch (sqlite3_column_type(stmt, c)) {
        case SQLITE_INTEGER:
          row.emplace_back(static_cast<int64_t>(sqlite3_column_int64(stmt, c)));
          break;
        case SQLITE_FLOAT:
          row.emplace_back(sqlite3_column_double(stmt, c));
          break;
        case SQLITE_NULL:
          row.emplace_back(nullptr);
          break;
        default: {
          const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(stmt, c));
          row.emplace_back(std::string(text ? text : ""));
        }
      }
    }
    rows.push_back(std::move(row));
  }
  sqlite3_finalize(stmt);
  return rows;
}

core::Status Database::Begin() { return Execute("BEGIN IMMEDIATE"); }
core::Status Database::Commit() { return Execute("COMMIT"); }
int64_t Database::LastInsertId() const { return sqlite3_last_insert_rowid(db_); }

std::string Database::IntegrityCheck() {
  auto rows = Query("PRAGMA integrity_check");
  if (!rows.ok()) return rows.message();
  return rows->empty() ? "no answer" : AsText((*rows)[0][0]);
}

int64_t AsInt(const Value& v) {
  if (const auto* n = std::get_if<int64_t>(&v)) return *n;
  if (const auto* d = std::get_if<double>(&v)) return static_cast<int64_t>(*d);
  return 0;
}

double AsDouble(const Value& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* n = std::get_if<int64_t>(&v)) return static_cast<double>(*n);
  return 0.0;
}

std::string AsText(const Value& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  if (const auto* n = std::get_if<int64_t>(&v)) return std::to_string(*n);
  if (const auto* d = std::get_if<double>(&v)) return std::to_string(*d);
  return {};
}

}  // namespace gf::analytics

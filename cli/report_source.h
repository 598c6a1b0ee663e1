// BuildReportFrom: a report over the database file at `path`, read on a connection of its own
// (so it can run beside the recorder); refuses a path that is not an existing file.
#pragma once

#include <filesystem>
#include <string>

#include <analytics/database.h>
#include <reports/report.h>

namespace gf::cli {

inline core::Result<reports::Report> BuildReportFrom(const std::string& path,
                                                     const reports::ReportQuery& query) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return core::Status::Error(path + ": no such database file");
  }
  auto db = analytics::Database::Open(path);
  if (!db.ok()) return db.status();
  auto report = reports::BuildReport(**db, query);
  if (report.ok()) report->database = path;
  return report;
}

}  // namespace gf::cli

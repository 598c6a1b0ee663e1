// The report as text (aligned tables, one per section) and as CSV (one table per section).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <core/status.h>
#include <reports/report.h>
#include <reports/report_tables.h>

namespace gf::reports {

std::string ReportText(const Report& report);
// Tables as aligned text, each after its title; and as CSV, each after a "# name" line.
std::string TablesText(const std::vector<Table>& tables);
std::string TablesCsv(const std::vector<Table>& tables);
// Every section as CSV, each after a "# name" line, separated by blank lines.
std::string ReportCsv(const Report& report);
// One file per section: DIR/conditions.csv, DIR/scenes.csv, ...
core::Status WriteCsvFiles(const Report& report, const std::filesystem::path& dir);

}  // namespace gf::reports

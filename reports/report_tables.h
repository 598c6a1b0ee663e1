// The report as tables, one per section, each cell both as text (for people: "80% [58%, 92%]",
// "32.3 (11.0)") and as plain values (for CSV: 0.8, 0.58, 0.92). report_text and report_csv draw
// these; what a section holds is decided here once.
#pragma once

#include <string>
#include <vector>

#include <reports/report.h>

namespace gf::reports {

struct Table {
  std::string name;                      // file-safe: "conditions"
  std::string title;                     // "Per condition (Table II)"
  std::vector<std::string> headers;      // text
  std::vector<std::string> csv_headers;  // plain
  std::vector<std::vector<std::string>> rows, csv_rows;
};

std::vector<Table> ReportTables(const Report& report);

}  // namespace gf::reports

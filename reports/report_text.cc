#include <cctype>
#include <fstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <reports/report_tables.h>
#include <reports/report_text.h>

namespace gf::reports {
namespace {

std::string Csv(const std::vector<std::string>& cells) {
  std::string line;
  for (size_t i = 0; i < cells.size(); ++i) {
    const std::string& c = cells[i];
    if (i) line += ',';
    if (c.find_first_of(",\"\n") == std::string::npos) {
      line += c;
    } else {
      line += '"';
      for (char ch : c) line += ch == '"' ? std::string("\"\"") : std::string(1, ch);
      line += '"';
    }
  }
  return line + "\n";
}

std::string CsvTable(const Table& t) {
  std::string out = Csv(t.csv_headers);
  for (const auto& row : t.csv_rows) out += Csv(row);
  return out;
}

}  // namespace

std::string TablesText(const std::vector<Table>& tables) {
  std::string out;
  for (const Table& t : tables) {
    out += "\n" + t.title + "\n";
    if (t.rows.empty()) {
      out += "  (none)\n";
      continue;
    }
    std::vector<size_t> width(t.headers.size());
    for (size_t i = 0; i < t.headers.size(); ++i) width[i] = t.headers[i].size();
    for (const auto& row : t.rows) {
      for (size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
    }
    // Names left, numbers right (by the first row's cell).
    std::vector<bool> left(t.headers.size());
    for (size_t i = 0; i < left.size(); ++i) {
      const std::string& first = t.rows[0][i];
      left[i] = !first.empty() && std::isalpha(static_cast<unsigned char>(first[0]));
    }
    auto line = [&](const std::vector<std::string>& cells) {
      std::string l = " ";
      for (size_t i = 0; i < cells.size(); ++i) {
        l += " " + (left[i] ? fmt::format("{:<{}}", cells[i], width[i])
                            : fmt::format("{:>{}}", cells[i], width[i]));
      }
      while (!l.empty() && l.back() == ' ') l.pop_back();
      return l + "\n";
    };
    out += line(t.headers);
    for (const auto& row : t.rows) out += line(row);
  }
  return out;
}

std::string TablesCsv(const std::vector<Table>& tables) {
  std::string out;
  for (const Table& t : tables) {
    if (!out.empty()) out += "\n";
    out += "# " + t.name + "\n" + CsvTable(t);
  }
  return out;
}

std::string ReportText(const Report& report) {
  std::string out = "guidefleet report: " + report.database + "\n";
  out += fmt::format("experiments: {}\n", fmt::join(report.experiments, ", "));
  out += TablesText(ReportTables(report));
  if (report.timelines_left_out > 0) {
    out += fmt::format("\n({} more groups have timelines; the HTML report draws the first {})\n",
                       report.timelines_left_out, report.timelines.size());
  }
  return out;
}

std::string ReportCsv(const Report& report) { return TablesCsv(ReportTables(report)); }

core::Status WriteCsvFiles(const Report& report, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    return core::Status::Error(dir.string() + ": cannot create the directory: " + ec.message());
  for (const Table& t : ReportTables(report)) {
    const auto path = dir / (t.name + ".csv");
    std::ofstream f(path);
    f << CsvTable(t);
    if (!f) return core::Status::Error(path.string() + ": cannot write");
  }
  return core::Status::Ok();
}

}  // namespace gf::reports

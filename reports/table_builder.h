// TableBuilder: builds one report Table (report_tables.h) a row at a time; each Add gives a text
// cell for people and its plain values for CSV. The first row's cells name the columns.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <reports/report.h>
#include <reports/report_tables.h>

namespace gf::reports {

// Plain values for CSV; an unknown (NaN) value is an empty cell.
inline std::string Number(double v, int digits = 3) {
  return std::isnan(v) ? std::string() : fmt::format("{:.{}f}", v, digits);
}

// Builds one table a row at a time: each Add* gives a text cell and its plain values.
class TableBuilder {
 public:
  TableBuilder(std::string name, std::string title) {
    table_.name = std::move(name);
    table_.title = std::move(title);
  }
  TableBuilder& Row() {
    table_.rows.emplace_back();
    table_.csv_rows.emplace_back();
    header_pass_ = table_.rows.size() == 1;
    return *this;
  }
  TableBuilder& Text(const std::string& header, const std::string& value) {
    Cell(header, value, {header}, {value});
    return *this;
  }
  TableBuilder& Count(const std::string& header, int value) {
    Cell(header, std::to_string(value), {header}, {std::to_string(value)});
    return *this;
  }
  TableBuilder& Decimal(const std::string& header, double value, int digits) {
    Cell(header, fmt::format("{:.{}f}", value, digits), {header}, {Number(value)});
    return *this;
  }
  TableBuilder& Seconds(const std::string& header, double value) {
    Cell(header + " s", fmt::format("{:.1f}", value), {header + "_s"}, {Number(value)});
    return *this;
  }
  TableBuilder& Failures(const FailureCounts& f) {
    return Count("planning fail", f.planning)
        .Count("execution fail", f.execution)
        .Count("time-outs", f.time_outs)
        .Count("other fail", f.other);
  }
  TableBuilder& Share(const std::string& header, double value) {
    Cell(header, fmt::format("{:.0f}%", 100.0 * value), {header}, {Number(value, 4)});
    return *this;
  }
  TableBuilder& RateCell(const std::string& header, const Rate& r) {
    Cell(header,
         fmt::format("{:.0f}% [{:.0f}%, {:.0f}%]", 100.0 * r.rate, 100.0 * r.ci.low,
                     100.0 * r.ci.high),
         {header + "_rate", header + "_ci_low", header + "_ci_high"},
         {Number(r.rate, 4), Number(r.ci.low, 4), Number(r.ci.high, 4)});
    return *this;
  }
  // Mean (sd), or with `with_ci` mean [ci]; unit in the header.
  TableBuilder& StatCell(const std::string& header, const Stat& s, bool with_ci = false) {
    std::string text = fmt::format("{:.1f} ({:.1f})", s.mean, s.sd);
    if (with_ci) {
      text = std::isnan(s.ci.low)
                 ? fmt::format("{:.1f} [n={}]", s.mean, s.n)
                 : fmt::format("{:.1f} [{:.1f}, {:.1f}]", s.mean, s.ci.low, s.ci.high);
    }
    Cell(header + (with_ci ? " [95% CI]" : " (sd)"), text,
         {header + "_mean", header + "_sd", header + "_ci_low", header + "_ci_high"},
         {Number(s.mean), Number(s.sd), Number(s.ci.low), Number(s.ci.high)});
    return *this;
  }
  // As StatCell (mean (sd)), or "-" with empty values when there is no sample (n = 0).
  TableBuilder& StatOrDash(const std::string& header, const Stat& s) {
    if (s.n > 0) return StatCell(header, s);
    Cell(header + " (sd)", "-",
         {header + "_mean", header + "_sd", header + "_ci_low", header + "_ci_high"},
         {"", "", "", ""});
    return *this;
  }
  TableBuilder& DifferenceCell(const Difference& d, bool percent) {
    const double k = percent ? 100.0 : 1.0;
    const char* unit = percent ? " pts" : "";
    Text("metric", d.metric);
    Cell("a", fmt::format("{:.2f}", k * d.a), {"a"}, {Number(d.a, 4)});
    Cell("b", fmt::format("{:.2f}", k * d.b), {"b"}, {Number(d.b, 4)});
    Cell("a - b [95% CI]",
         std::isnan(d.ci.low) ? fmt::format("{:+.2f} [too few runs]{}", k * d.difference, unit)
                              : fmt::format("{:+.2f} [{:+.2f}, {:+.2f}]{}", k * d.difference,
                                            k * d.ci.low, k * d.ci.high, unit),
         {"difference", "ci_low", "ci_high"},
         {Number(d.difference, 4), Number(d.ci.low, 4), Number(d.ci.high, 4)});
    return *this;
  }
  Table Take() { return std::move(table_); }

 private:
  void Cell(const std::string& header, const std::string& text,
            const std::vector<std::string>& csv_headers, const std::vector<std::string>& values) {
    if (header_pass_) {
      table_.headers.push_back(header);
      table_.csv_headers.insert(table_.csv_headers.end(), csv_headers.begin(), csv_headers.end());
    }
    table_.rows.back().push_back(text);
    table_.csv_rows.back().insert(table_.csv_rows.back().end(), values.begin(), values.end());
  }
  Table table_;
  bool header_pass_ = false;
};

}  // namespace gf::reports

// guidefleet report: the reports over a database (docs/metrics.md), as text, CSV, JSON or HTML.
#include <filesystem>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cli/command_output.h>
#include <cli/commands.h>
#include <cli/report_source.h>
#include <reports/paper_tables.h>
#include <reports/report_html.h>
#include <reports/report_json.h>
#include <reports/report_text.h>

namespace gf::cli {
namespace {

struct ReportArgs {
  std::string db;
  std::string experiment;
  std::string condition;
  std::string format = "text";
  std::string out;
  std::string compare;
  int timelines = 8;
  bool paper = false;
};

// --paper: our figures beside the paper's (reports/paper_tables.h), as text or CSV.
int PrintPaperTables(const ReportArgs& args, const reports::Report& report) {
  const std::vector<reports::Table> tables = reports::PaperTables(report);
  std::string text;
  if (args.format == "csv") {
    text = reports::TablesCsv(tables);
  } else {
    text = fmt::format(
        "guidefleet report --paper: {}\nexperiments: {}\nPapallas & Dogar, ICRA 2020, beside "
        "our runs: success with 95% Wilson intervals, times as mean (sd) in seconds\n",
        report.database, fmt::join(report.experiments, ", "));
    text += reports::TablesText(tables);
  }
  return PrintOrWrite("report", text, args.out);
}

int RunReport(const ReportArgs& args) {
  reports::ReportQuery query;
  query.experiment = args.experiment;
  query.condition = args.condition;
  query.max_timelines = args.timelines;
  if (!args.compare.empty()) {
    const size_t comma = args.compare.find(',');
    if (comma == std::string::npos || comma == 0 || comma + 1 == args.compare.size() ||
        args.compare.find(',', comma + 1) != std::string::npos) {
      fmt::print(stderr, "guidefleet report: --compare takes two condition names, A,B (got '{}')\n",
                 args.compare);
      return 2;
    }
    query.compare_a = args.compare.substr(0, comma);
    query.compare_b = args.compare.substr(comma + 1);
  }
  if (args.paper && args.format != "text" && args.format != "csv") {
    fmt::print(stderr, "guidefleet report: --paper is written as text or csv, not {}\n",
               args.format);
    return 2;
  }
  auto report = BuildReportFrom(args.db, query);
  if (!report.ok()) {
    fmt::print(stderr, "guidefleet report: {}\n", report.message());
    return 1;
  }
  if (args.paper) return PrintPaperTables(args, *report);
  if (args.format == "csv" && !args.out.empty() &&
      std::filesystem::path(args.out).extension() != ".csv") {
    if (core::Status s = reports::WriteCsvFiles(*report, args.out); !s.ok()) {
      fmt::print(stderr, "guidefleet report: {}\n", s.message());
      return 1;
    }
    fmt::print(stderr, "wrote one CSV file per section into {}/\n", args.out);
    return 0;
  }
  std::string text;
  if (args.format == "json") {
    text = reports::ReportJson(*report).dump(2) + "\n";
  } else if (args.format == "csv") {
    text = reports::ReportCsv(*report);
  } else if (args.format == "html") {
    text = reports::ReportHtml(*report);
  } else {
    text = reports::ReportText(*report);
  }
  return PrintOrWrite("report", text, args.out);
}

}  // namespace

void RegisterReportCommand(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* report = root.add_subcommand(
      "report",
      "Reports over a database: success, guidance, planning and idle time, per "
      "condition, scene, robot and operator, with 95% intervals (docs/metrics.md)");
  report->add_option("db", args->db, "The guidefleet database")->required();
  report->add_option("--experiment", args->experiment,
                     "Only the runs of the experiment of this name (default: every experiment)");
  report->add_option("--condition", args->condition, "Only this condition");
  report->add_option("--format", args->format, "text, csv, json or html")
      ->check(CLI::IsMember({"text", "csv", "json", "html"}))
      ->capture_default_str();
  report->add_option("--out", args->out,
                     "Write here instead of standard output (csv: a DIRECTORY gets one file per "
                     "section)");
  report->add_option("--compare", args->compare,
                     "A,B: the difference between conditions A and B, with 95% intervals");
  report->add_option("--timelines", args->timelines, "Groups of robots to draw timelines for")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  report->add_flag("--paper", args->paper,
                   "Our figures beside the paper's Fig. 6, Table I and Table II, matched by what "
                   "each condition ran (text or csv)");
  report->callback([args, &exit_code] { exit_code = RunReport(*args); });
}

}  // namespace gf::cli

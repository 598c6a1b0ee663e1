// guidefleet capacity: how many operators a fleet needs (docs/capacity.md). A discrete-event
// simulation over the real operator queue, with the workload drawn from a database's runs (or the
// stated model of the paper's runs when no database is given), optionally validated against the
// measured runs of an experiment.
#include <chrono>
#include <filesystem>
#include <memory>
#include <set>

#include <capacity/capacity_html.h>
#include <capacity/capacity_plan.h>
#include <capacity/capacity_text.h>
#include <capacity/validation.h>
#include <fmt/format.h>

#include <analytics/database.h>
#include <analytics/run_reader.h>
#include <cli/command_output.h>
#include <cli/commands.h>
#include <cli/positive.h>

namespace gf::cli {
namespace {

struct CapacityArgs {
  std::string db;
  std::string experiment;
  std::string condition;
  std::string robots = "1,2,4,8,16,32,64,128,256,512,1000";
  std::string operators = "1,2,3,4,5,6,8,10,12,16,20,25,30,40,50";
  std::string policy = "all";
  double idle_target_s = 14.8;
  int max_operators = 50;
  int cores = 0;
  uint64_t seed = 1;
  std::string format = "text";
  std::string out;
  bool validate = false;
  std::string fit_condition;
  int replications = 200;
};

// "1,2,4" or "1-50" or a mix ("1-4,8,16"): ascending, without repeats, each within [1, max].
core::Result<std::vector<int>> ParseCounts(const std::string& text, int max, const char* what) {
  std::set<int> counts;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    int low = 0;
    int high = 0;
    char dash = 0;
    char extra = 0;
    const int read = std::sscanf(item.c_str(), "%d%c%d%c", &low, &dash, &high, &extra);
    if (read == 1) {
      high = low;
    } else if (read != 3 || dash != '-') {
      return core::Status::Error(fmt::format("{}: '{}' is not a count or a range A-B", what, item));
    }
    if (low < 1 || high > max || low > high) {
      return core::Status::Error(
          fmt::format("{}: '{}' must lie within 1..{}, low to high", what, item, max));
    }
    for (int v = low; v <= high; ++v) counts.insert(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return std::vector<int>(counts.begin(), counts.end());
}

int Fail(const std::string& message, int code) {
  fmt::print(stderr, "guidefleet capacity: {}\n", message);
  return code;
}

int RunCapacity(const CapacityArgs& args) {
  capacity::PlanOptions plan_options;
  auto robots = ParseCounts(args.robots, 10000, "--robots");
  if (!robots.ok()) return Fail(robots.message(), 2);
  auto operators = ParseCounts(args.operators, 1000, "--operators");
  if (!operators.ok()) return Fail(operators.message(), 2);
  plan_options.robots = *robots;
  plan_options.operators = *operators;
  if (args.policy != "all") {
    const auto p = operator_queue::ParsePolicy(args.policy);
    if (!p) {
      return Fail(fmt::format("--policy: '{}' is not one of all, {}", args.policy,
                              operator_queue::PolicyNames()),
                  2);
    }
    plan_options.policies = {*p};
  }
  plan_options.idle_target_s = args.idle_target_s;
  plan_options.max_operators = args.max_operators;
  plan_options.cores = args.cores;
  plan_options.seed = args.seed;
  if (args.validate && args.db.empty()) {
    return Fail("--validate compares with measured runs: give the database they are in", 2);
  }

  capacity::Workload workload;
  std::optional<capacity::Validation> validation;
  if (args.db.empty()) {
    workload = capacity::StatedWorkload(args.seed);
  } else {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(args.db, ec)) {
      return Fail(args.db + ": no such database file", 1);
    }
    auto db = analytics::Database::Open(args.db);
    if (!db.ok()) return Fail(db.message(), 1);
    analytics::RunReader reader(**db);
    const analytics::RunSelection selection{args.experiment, args.condition};
    auto runs = reader.Runs(selection);
    if (!runs.ok()) return Fail(runs.message(), 1);
    auto requests = reader.Requests(selection);
    if (!requests.ok()) return Fail(requests.message(), 1);
    std::string source = args.db;
    if (!args.experiment.empty()) source += ", experiment " + args.experiment;
    if (!args.condition.empty()) source += ", condition " + args.condition;
    source += fmt::format(" ({} runs)", runs->size());
    auto drawn = capacity::WorkloadFromRecords(*runs, *requests, source);
    if (!drawn.ok()) return Fail(drawn.message(), 1);
    workload = std::move(*drawn);
    if (args.validate) {
      // Every condition of the experiment: the records the workload came from, unless a condition
      // narrowed those.
      const analytics::RunSelection experiment{args.experiment, ""};
      const bool narrowed = !args.condition.empty();
      auto all_runs = narrowed ? reader.Runs(experiment) : std::move(runs);
      auto all_requests = narrowed ? reader.Requests(experiment) : std::move(requests);
      auto conditions = reader.Conditions(experiment);
      if (!all_runs.ok() || !all_requests.ok() || !conditions.ok()) {
        return Fail("cannot read the runs to validate against", 1);
      }
      capacity::ValidationOptions v;
      v.fit_condition = args.fit_condition;
      v.cores = args.cores;
      v.replications = args.replications;
      v.seed = args.seed;
      auto checked = capacity::Validate(*all_runs, *all_requests, *conditions, v);
      if (!checked.ok()) return Fail(checked.message(), 1);
      validation = std::move(*checked);
    }
  }
  if (workload.unanswered_requests > 0) {
    fmt::print(stderr, "{} requests ended unanswered (withdrawn, expired): counted as work\n",
               workload.unanswered_requests);
  }

  const auto started = std::chrono::steady_clock::now();
  const capacity::CapacityPlan plan = capacity::PlanCapacity(
      workload, plan_options, [](const std::string& line) { fmt::print(stderr, "{}\n", line); });
  const double took_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  fmt::print(stderr, "{} simulations in {:.1f} s\n", plan.simulations, took_s);

  std::string text;
  if (args.format == "csv") {
    text = capacity::PlanCsv(plan);
  } else if (args.format == "html") {
    text = capacity::CapacityHtml(plan, validation ? &*validation : nullptr);
  } else {
    text = capacity::PlanText(plan);
    if (validation) text += "\n" + capacity::ValidationText(*validation);
  }
  return PrintOrWrite("capacity", text, args.out);
}

}  // namespace

void RegisterCapacityCommand(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<CapacityArgs>();
  CLI::App* c = root.add_subcommand(
      "capacity",
      "How many operators a fleet needs: a discrete-event simulation of N robots and M operators "
      "over the real operator queue, drawn from a database's runs (docs/capacity.md)");
  c->add_option("db", args->db,
                "A guidefleet database whose runs the robots and operators are drawn from "
                "(default: the stated model of the paper's runs)");
  c->add_option("--experiment", args->experiment, "Only the runs of this experiment");
  c->add_option("--condition", args->condition, "Only the runs of this condition");
  c->add_option("--robots", args->robots, "Fleet sizes N: a list and/or ranges, e.g. 1-8,16,1000")
      ->capture_default_str();
  c->add_option("--operators", args->operators, "Operator counts M, as --robots")
      ->capture_default_str();
  c->add_option("--policy", args->policy, "A queue policy, or all")->capture_default_str();
  c->add_option("--idle-target", args->idle_target_s,
                "The idle time per run (s) that 'operators needed' keeps to")
      ->check(kPositive)
      ->capture_default_str();
  c->add_option("--max-operators", args->max_operators,
                "Where the search for 'operators needed' stops")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  c->add_option("--cores", args->cores,
                "The cores the robots' work shares (0: each robot computes on its own)")
      ->check(CLI::Range(0, 4096))
      ->capture_default_str();
  c->add_option("--seed", args->seed, "The simulations' seed")->capture_default_str();
  c->add_option("--format", args->format, "text, csv or html")
      ->check(CLI::IsMember({"text", "csv", "html"}))
      ->capture_default_str();
  c->add_option("--out", args->out, "Write here instead of standard output");
  c->add_flag("--validate", args->validate,
              "Set the predicted idle time per run beside the measured runs of each condition "
              "(with --experiment: that experiment's)");
  c->add_option("--fit-condition", args->fit_condition,
                "With --validate: the condition the 'fit' prediction is drawn from (default: the "
                "one with the fewest robots)");
  c->add_option("--replications", args->replications,
                "With --validate: simulated repetitions of each condition")
      ->check(CLI::Range(2, 100000))
      ->capture_default_str();
  c->callback([args, &exit_code] { exit_code = RunCapacity(*args); });
}

}  // namespace gf::cli

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <toml++/toml.h>

#include <core/check.h>
#include <operator_queue/policy.h>
#include <orchestrator/experiment.h>
#include <sim/builtin_scenes.h>
#include <sim/scene_files.h>

namespace gf::orchestrator {

const char* const kDefaultExperimentToml = R"(# The built-in experiment of `guidefleet run`.
name = "default"
seed = 1
time_limit_s = 300
push_time_limit_s = 10
planner = "rrt"
budget_clock = "wall"
physics = "fast"
repetitions = 1

[operator]
kind = "synthetic"
policy = "fifo"

[[condition]]
name = "parallel"
scenes = ["builtin:paper-s1", "builtin:paper-s5", "builtin:paper-s8", "builtin:paper-s9"]
robots = 4
guidance = "operator"
)";

namespace {

namespace fs = std::filesystem;

// Collects problems as "FILE:LINE: KEY: message".
class Problems {
 public:
  explicit Problems(std::string origin) : origin_(std::move(origin)) {}
  void Add(const toml::node* node, const std::string& key, const std::string& message) {
    std::string where = origin_;
    if (node != nullptr && node->source().begin.line > 0)
      where += ":" + std::to_string(node->source().begin.line);
    lines_.push_back(where + ": " + key + ": " + message);
  }
  bool empty() const { return lines_.empty(); }
  std::string Join() const {
    std::string out;
    for (const std::string& l : lines_) out += (out.empty() ? "" : "\n") + l;
    return out;
  }

 private:
  std::string origin_;
  std::vector<std::string> lines_;
};

void RejectUnknown(const toml::table& table, std::initializer_list<const char*> known,
                   const std::string& prefix, Problems& problems) {
  for (const auto& [key, node] : table) {
    const std::string k(key.str());
    if (std::none_of(known.begin(), known.end(), [&](const char* n) { return k == n; })) {
      problems.Add(&node, prefix + k,
                   fmt::format("unknown key; expected one of {}", fmt::join(known, ", ")));
    }
  }
}

template <typename T>
void Read(const toml::table& table, const char* key, const std::string& prefix, T& out,
          Problems& problems, const char* expected) {
  const toml::node* node = table.get(key);
  if (node == nullptr) return;
  if constexpr (std::is_same_v<T, double>) {
    if (auto v = node->value<double>()) {
      out = *v;
      return;
    }
  } else if constexpr (std::is_same_v<T, bool>) {
    if (auto v = node->value<bool>()) {
      out = *v;
      return;
    }
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (auto v = node->value<std::string>()) {
      out = *v;
      return;
    }
  } else {
    if (auto v = node->value<int64_t>(); v && *v >= 0) {
      out = static_cast<T>(*v);
      return;
    }
  }
  problems.Add(node, prefix + key, std::string("expected ") + expected);
}

void OneOf(const toml::table& table, const char* key, const std::string& prefix,
           const std::string& value, std::initializer_list<const char*> allowed,
           Problems& problems) {
  if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return value == a; })) {
    problems.Add(table.get(key), prefix + key,
                 fmt::format("\"{}\" is not one of {}", value, fmt::join(allowed, ", ")));
  }
}

// An enum given by name (core's name tables): left as it is when the key is absent.
template <typename E, size_t N>
void ReadName(const toml::table& table, const char* key, const std::string& prefix, E& out,
              const core::EnumNames<E, N>& names, Problems& problems) {
  const toml::node* node = table.get(key);
  if (node == nullptr) return;
  const auto text = node->value<std::string>();
  if (!text) {
    problems.Add(node, prefix + key, "expected one of " + names.List());
  } else if (const auto value = names.Parse(*text)) {
    out = *value;
  } else {
    problems.Add(node, prefix + key, "\"" + *text + "\" is not one of " + names.List());
  }
}

// A directory (its *.json), a glob-free file, a builtin name, or a list of those.
void ResolveScenes(const toml::node* node, const fs::path& base, const std::string& key,
                   Condition& c, Problems& problems) {
  std::vector<std::string> items;
  if (node == nullptr) {
    problems.Add(nullptr, key, "missing; expected a directory, a file or a list of scene files");
    return;
  }
  if (auto s = node->value<std::string>()) {
    items.push_back(*s);
  } else if (const toml::array* list = node->as_array()) {
    for (const toml::node& item : *list) {
      if (auto path = item.value<std::string>()) {
        items.push_back(*path);
      } else {
        problems.Add(&item, key, "expected scene paths as strings");
      }
    }
  } else {
    problems.Add(node, key, "expected a directory, a file or a list of scene files");
    return;
  }
  for (const std::string& item : items) {
    if (item.starts_with(sim::kBuiltinPrefix)) {
      c.scene_specs.push_back(item);
      continue;
    }
    const fs::path path = fs::path(item).is_absolute() ? fs::path(item) : base / item;
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      auto files = sim::SceneFilesIn(path);
      if (!files.ok()) {
        problems.Add(node, key, files.message());
      } else {
        c.scene_specs.insert(c.scene_specs.end(), files->begin(), files->end());
      }
    } else if (fs::exists(path, ec)) {
      c.scene_specs.push_back(path.string());
    } else {
      problems.Add(node, key, path.string() + " does not exist");
    }
  }
  for (const std::string& spec : c.scene_specs) {
    auto scene = sim::LoadSceneSpec(spec);
    if (!scene.ok()) {
      problems.Add(node, key, scene.message());
    } else {
      c.scenes.push_back(std::move(scene).value());
    }
  }
}

// [[robot]] tables: a ros2 robot (with its hardware twin) in place of a simulated one.
void ReadRobots(const toml::table& root, Experiment& x, Problems& problems) {
  const toml::node* node = root.get("robot");
  if (node == nullptr) return;
  const toml::array* robots = node->as_array();
  if (robots == nullptr) {
    problems.Add(node, "robot", "expected [[robot]] tables");
    return;
  }
  const int most = x.MaxRobots();
  std::set<std::string> ids;
  for (size_t i = 0; i < robots->size(); ++i) {
    const std::string prefix = "robot[" + std::to_string(i) + "].";
    const toml::table* t = (*robots)[i].as_table();
    if (t == nullptr) {
      problems.Add(&(*robots)[i], "robot[" + std::to_string(i) + "]", "expected a table");
      continue;
    }
    RejectUnknown(*t,
                  {"id", "backend", "namespace", "twin", "friction_scale", "mass_scale",
                   "pose_noise", "max_speed"},
                  prefix, problems);
    RobotSpec r;
    Read(*t, "id", prefix, r.id, problems, "a robot id, r1 ... rN");
    bool known = false;
    for (int k = 1; k <= most; ++k) known = known || r.id == LocalRobotId(k);
    if (!known) {
      problems.Add(t->contains("id") ? t->get("id") : t, prefix + "id",
                   "'" + r.id + "': expected one of r1 ... r" + std::to_string(most) +
                       " (the most robots a condition runs at once)");
    } else if (!ids.insert(r.id).second) {
      problems.Add(t->get("id"), prefix + "id", "robot " + r.id + " is configured twice");
    }
    Read(*t, "backend", prefix, r.backend, problems, "\"sim\" or \"ros2\"");
    OneOf(*t, "backend", prefix, r.backend, {"sim", "ros2"}, problems);
    r.ns = r.id;
    Read(*t, "namespace", prefix, r.ns, problems, "a ROS 2 namespace");
    Read(*t, "twin", prefix, r.twin, problems, "true or false");
    Read(*t, "pose_noise", prefix, r.pose_noise_m, problems, "a distance in metres");
    if (r.pose_noise_m < 0.0)
      problems.Add(t->get("pose_noise"), prefix + "pose_noise", "must not be negative");
    Read(*t, "max_speed", prefix, r.max_speed, problems, "a speed in m/s");
    if (t->contains("max_speed") && !(r.max_speed > 0.0))
      problems.Add(t->get("max_speed"), prefix + "max_speed", "must be positive");
    for (auto [key, lo, hi] : {std::tuple{"friction_scale", &r.friction_min, &r.friction_max},
                               std::tuple{"mass_scale", &r.mass_min, &r.mass_max}}) {
      const toml::node* range = t->get(key);
      if (range == nullptr) continue;
      const toml::array* a = range->as_array();
      const auto first = a != nullptr && a->size() == 2 ? (*a)[0].value<double>() : std::nullopt;
      const auto second = a != nullptr && a->size() == 2 ? (*a)[1].value<double>() : std::nullopt;
      if (!first || !second || !(*first > 0.0) || !(*second >= *first)) {
        problems.Add(range, prefix + key, "expected [A, B] with 0 < A <= B, as in [0.5, 1.5]");
        continue;
      }
      *lo = *first;
      *hi = *second;
    }
    const bool physics = t->contains("friction_scale") || t->contains("mass_scale") ||
                         t->contains("pose_noise") || t->contains("twin") ||
                         t->contains("max_speed");
    if (r.backend == "sim" && (physics || t->contains("namespace")))
      problems.Add(t, prefix + "backend",
                   "namespace, twin and the twin's physics are for backend = \"ros2\"");
    x.robots.push_back(std::move(r));
  }
}

}  // namespace

int Experiment::MaxRobots() const {
  int most = 1;
  for (const Condition& c : conditions) most = std::max(most, c.robots);
  return most;
}

core::Result<Experiment> ParseExperiment(const std::string& text, const std::string& origin,
                                         const fs::path& base_dir) {
  toml::table root;
  try {
    root = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    return core::Status::Error(origin + ":" + std::to_string(e.source().begin.line) +
                               ": invalid TOML: " + std::string(e.description()));
  }
  Problems problems(origin);
  Experiment x;
  x.source = origin;
  x.text = text;
  RejectUnknown(root, {"name",        "seed",         "time_limit_s",     "push_time_limit_s",
                       "planner",     "budget_clock", "physics",          "lookahead",
                       "speculate",   "suggest",      "fallback_after_s", "reach_first_s",
                       "execution",   "repetitions",  "max_iterations",   "rerun_on_worker_loss",
                       "robot_cores", "operator",     "condition",        "robot"},
                "", problems);
  if (auto name = root["name"].value<std::string>()) {
    x.name = *name;
  } else {
    problems.Add(root.get("name"), "name",
                 "missing or not a string; expected the experiment's name");
  }
  Read(root, "seed", "", x.seed, problems, "a non-negative integer");
  Read(root, "time_limit_s", "", x.time_limit_s, problems, "a number of seconds");
  Read(root, "push_time_limit_s", "", x.push_time_limit_s, problems, "a number of seconds");
  ReadName(root, "planner", "", x.planner, core::kPlannerNames, problems);
  ReadName(root, "budget_clock", "", x.budget_clock, core::kBudgetClockNames, problems);
  ReadName(root, "physics", "", x.physics, core::kPhysicsNames, problems);
  Read(root, "lookahead", "", x.lookahead, problems, "true or false");
  Read(root, "speculate", "", x.speculate, problems, "true or false");
  Read(root, "suggest", "", x.suggest, problems, "true or false");
  Read(root, "fallback_after_s", "", x.fallback_after_s, problems, "a number of seconds");
  Read(root, "reach_first_s", "", x.reach_first_s, problems, "a number of seconds");
  ReadName(root, "execution", "", x.execution, core::kExecutionPaceNames, problems);
  Read(root, "repetitions", "", x.repetitions, problems, "a positive integer");
  Read(root, "max_iterations", "", x.max_iterations, problems, "a non-negative integer");
  Read(root, "rerun_on_worker_loss", "", x.rerun_on_worker_loss, problems, "true or false");
  Read(root, "robot_cores", "", x.robot_cores, problems, "a number of cores");
  if (root.contains("robot_cores") && !(x.robot_cores > 0.0 && x.robot_cores <= 64.0))
    problems.Add(root.get("robot_cores"), "robot_cores", "must be more than 0 and at most 64");
  if (x.time_limit_s <= 0.0)
    problems.Add(root.get("time_limit_s"), "time_limit_s", "must be positive");
  if (x.push_time_limit_s <= 0.0)
    problems.Add(root.get("push_time_limit_s"), "push_time_limit_s", "must be positive");
  if (x.repetitions < 1) problems.Add(root.get("repetitions"), "repetitions", "must be at least 1");
  if (const toml::table* op = root["operator"].as_table()) {
    RejectUnknown(*op, {"kind", "policy", "switching_cost_s", "count"}, "operator.", problems);
    Read(*op, "count", "operator.", x.operator_count, problems, "a positive integer");
    if (x.operator_count < 1 || x.operator_count > kMaxSyntheticOperators) {
      problems.Add(
          op->get("count"), "operator.count",
          "must be 1 to " + std::to_string(kMaxSyntheticOperators) + " synthetic operators");
    }
    ReadName(*op, "kind", "operator.", x.operator_kind, core::kOperatorKindNames, problems);
    Read(*op, "policy", "operator.", x.policy, problems, "a queue policy");
    Read(*op, "switching_cost_s", "operator.", x.operator_switching_cost_s, problems,
         "a number of seconds");
    if (!operator_queue::ParsePolicy(x.policy)) {
      problems.Add(op->get("policy"), "operator.policy",
                   "\"" + x.policy + "\" is not one of " + operator_queue::PolicyNames());
    }
  } else if (root.contains("operator")) {
    problems.Add(root.get("operator"), "operator", "expected a table [operator]");
  }
  const toml::array* conditions = root["condition"].as_array();
  if (conditions == nullptr || conditions->empty()) {
    problems.Add(root.get("condition"), "condition",
                 "missing; expected at least one [[condition]]");
  } else {
    std::set<std::string> names;
    for (size_t i = 0; i < conditions->size(); ++i) {
      const toml::table* t = (*conditions)[i].as_table();
      const std::string prefix = "condition[" + std::to_string(i) + "].";
      if (t == nullptr) {
        problems.Add(&(*conditions)[i], "condition[" + std::to_string(i) + "]", "expected a table");
        continue;
      }
      RejectUnknown(*t,
                    {"name", "scenes", "robots", "guidance", "planner", "time_limit_s",
                     "push_time_limit_s", "budget_clock", "physics", "lookahead", "speculate",
                     "suggest", "fallback_after_s", "reach_first_s", "execution"},
                    prefix, problems);
      Condition c;
      c.planner = x.planner;
      c.time_limit_s = x.time_limit_s;
      c.push_time_limit_s = x.push_time_limit_s;
      c.budget_clock = x.budget_clock;
      c.physics = x.physics;
      c.lookahead = x.lookahead;
      c.speculate = x.speculate;
      c.suggest = x.suggest;
      c.fallback_after_s = x.fallback_after_s;
      c.reach_first_s = x.reach_first_s;
      c.execution = x.execution;
      if (auto name = (*t)["name"].value<std::string>()) {
        c.name = *name;
        if (!names.insert(c.name).second)
          problems.Add(t->get("name"), prefix + "name", "duplicate condition name");
      } else {
        problems.Add(t, prefix + "name", "missing; expected the condition's name");
      }
      Read(*t, "robots", prefix, c.robots, problems, "a positive integer");
      if (c.robots < 1) problems.Add(t->get("robots"), prefix + "robots", "must be at least 1");
      ReadName(*t, "guidance", prefix, c.guidance, core::kJobGuidanceNames, problems);
      ReadName(*t, "planner", prefix, c.planner, core::kPlannerNames, problems);
      Read(*t, "time_limit_s", prefix, c.time_limit_s, problems, "a number of seconds");
      Read(*t, "push_time_limit_s", prefix, c.push_time_limit_s, problems, "a number of seconds");
      ReadName(*t, "budget_clock", prefix, c.budget_clock, core::kBudgetClockNames, problems);
      ReadName(*t, "physics", prefix, c.physics, core::kPhysicsNames, problems);
      Read(*t, "lookahead", prefix, c.lookahead, problems, "true or false");
      Read(*t, "speculate", prefix, c.speculate, problems, "true or false");
      Read(*t, "suggest", prefix, c.suggest, problems, "true or false");
      Read(*t, "fallback_after_s", prefix, c.fallback_after_s, problems, "a number of seconds");
      Read(*t, "reach_first_s", prefix, c.reach_first_s, problems, "a number of seconds");
      ReadName(*t, "execution", prefix, c.execution, core::kExecutionPaceNames, problems);
      if (c.fallback_after_s < 0.0) {
        problems.Add(t->get("fallback_after_s"), prefix + "fallback_after_s",
                     "must be 0 (off) or a positive number of seconds");
      } else if (c.fallback_after_s > 0.0 && !c.suggest) {
        problems.Add(t->get("fallback_after_s"), prefix + "fallback_after_s",
                     "needs suggest = true: a robot falls back on its suggestion");
      }
      if (!(c.reach_first_s >= 0.0) || !std::isfinite(c.reach_first_s)) {
        problems.Add(t->get("reach_first_s"), prefix + "reach_first_s",
                     "must be 0 (off) or a positive number of seconds");
      }
      ResolveScenes(t->get("scenes"), base_dir, prefix + "scenes", c, problems);
      x.conditions.push_back(std::move(c));
    }
  }
  ReadRobots(root, x, problems);
  if (x.robot_cores > 0.0 && !x.robots.empty())
    problems.Add(root.get("robot_cores"), "robot_cores",
                 "a scale model is for simulated robots; drop the [[robot]] tables");
  if (!problems.empty()) return core::Status::Error(problems.Join());
  return x;
}

core::Result<Experiment> LoadExperiment(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return core::Status::Error(file.string() + ": cannot read the experiment file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseExperiment(text.str(), file.string(), fs::absolute(file).parent_path());
}

Experiment DefaultExperiment() {
  auto x = ParseExperiment(kDefaultExperimentToml, "built-in", fs::current_path());
  GF_CHECK(x.ok(), x.message());
  return std::move(x).value();
}

}  // namespace gf::orchestrator

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include <core/enum_names.h>
#include <orchestrator/jobs_file.h>
#include <sim/builtin_scenes.h>

namespace gf::orchestrator {

core::Result<std::vector<Submission>> ParseJobsFile(const std::string& text,
                                                    const std::string& origin,
                                                    const std::filesystem::path& base_dir,
                                                    const Submission& defaults) {
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (!doc.is_array()) return core::Status::Error(origin + ": expected a JSON list of jobs");
  std::vector<Submission> out;
  for (size_t i = 0; i < doc.size(); ++i) {
    const nlohmann::json& j = doc[i];
    const std::string at = origin + ": [" + std::to_string(i) + "]";
    if (!j.is_object() || !j.contains("scene") || !j["scene"].is_string()) {
      return core::Status::Error(at + ": expected an object with \"scene\"");
    }
    Submission s = defaults;
    s.scene = j["scene"].get<std::string>();
    if (!s.scene.starts_with(sim::kBuiltinPrefix) && std::filesystem::path(s.scene).is_relative()) {
      s.scene = (base_dir / s.scene).string();
    }
    // An enum by name from the job's `key`, or the default; a bad name is refused with the list.
    auto name = [&](const char* key, auto& field, const auto& names) -> core::Status {
      if (!j.contains(key)) return core::Status::Ok();
      const auto value = j[key].is_string() ? names.Parse(j[key].get<std::string>()) : std::nullopt;
      if (!value) {
        return core::Status::Error(at + ": " + key + ": " + j[key].dump() + " is not one of " +
                                   names.List());
      }
      field = *value;
      return core::Status::Ok();
    };
    for (const core::Status& st :
         {name("guidance", s.settings.guidance, core::kJobGuidanceNames),
          name("planner", s.settings.planner, core::kPlannerNames),
          name("budget_clock", s.settings.budget_clock, core::kBudgetClockNames),
          name("physics", s.settings.physics, core::kPhysicsNames)}) {
      if (!st.ok()) return st;
    }
    if (j.contains("seed") && !j["seed"].is_number_unsigned()) {
      return core::Status::Error(at + ": seed must be a whole number from 0 up");
    }
    try {
      s.settings.time_limit_s = j.value("time_limit_s", s.settings.time_limit_s);
      s.settings.push_time_limit_s = j.value("push_time_limit_s", s.settings.push_time_limit_s);
      s.seed = j.value("seed", s.seed);
    } catch (const nlohmann::json::exception& e) {
      return core::Status::Error(at + ": " + e.what());
    }
    for (const auto& [key, value] :
         {std::pair{"time_limit_s", s.settings.time_limit_s},
          std::pair{"push_time_limit_s", s.settings.push_time_limit_s}}) {
      if (!std::isfinite(value) || value <= 0.0) {
        return core::Status::Error(at + ": " + key + " must be a positive number of seconds");
      }
    }
    out.push_back(s);
  }
  return out;
}

core::Result<std::vector<Submission>> ReadJobsFile(const std::string& path,
                                                   const Submission& defaults) {
  std::ifstream in(path);
  if (!in) return core::Status::Error(path + ": cannot read the jobs file");
  std::stringstream text;
  text << in.rdbuf();
  return ParseJobsFile(text.str(), path, std::filesystem::absolute(path).parent_path(), defaults);
}

}  // namespace gf::orchestrator

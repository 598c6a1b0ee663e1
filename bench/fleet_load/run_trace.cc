#include "run_trace.h"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace gf::bench {

core::Result<TraceFile> LoadTraces(const std::string& path) {
  std::ifstream in(path);
  if (!in) return core::Status::Error("cannot read the trace file " + path);
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json doc = nlohmann::json::parse(text.str(), nullptr, false);
  if (!doc.is_object() || !doc.contains("runs") || !doc["runs"].is_array())
    return core::Status::Error(path + " is not a trace file (an object with \"runs\")");
  TraceFile file;
  file.source = doc.value("source", path);
  for (const nlohmann::json& run : doc["runs"]) {
    RunTrace trace;
    trace.scene = run.value("scene", "");
    for (const nlohmann::json& s : run.value("segments", nlohmann::json::array())) {
      if (!s.is_array() || s.size() != 3 || !s[0].is_string() || !s[1].is_string() ||
          !s[2].is_number())
        return core::Status::Error(path + ": a segment is not [state, phase, seconds]");
      const auto state = core::kRobotStateNames.Parse(s[0].get<std::string>());
      if (!state) return core::Status::Error(path + ": unknown state " + s[0].dump());
      trace.segments.push_back({*state, s[1].get<std::string>(), s[2].get<double>()});
    }
    trace.result_json = run.value("result", nlohmann::json::object()).dump();
    if (!trace.segments.empty()) file.runs.push_back(std::move(trace));
  }
  if (file.runs.empty()) return core::Status::Error(path + " has no run with segments");
  return file;
}

}  // namespace gf::bench

// ScriptedGuidance: a fixed list of actions from a JSON file, e.g. a recorded human session:
//   {"actions": [{"object": "o4", "target": [1.55, 0.12], "decision_time_s": 3.1},
//                {"object": "o8", "target": [1.62, -0.2]},
//                {"reach": true}]}
// Objects are named as in the scene; decision_time_s (optional, default 0) replays the operator's
// time. When the list runs out, it reaches.
#pragma once

#include <filesystem>
#include <memory>

#include <core/status.h>
#include <worker/guidance/guidance_source.h>

namespace gf::worker::guidance {

class ScriptedGuidance : public GuidanceSource {
 public:
  struct Step {
    core::HighLevelAction action;
    double decision_time_s = 0.0;
  };

  // Errors name the file, the entry and what was expected.
  static core::Result<std::unique_ptr<ScriptedGuidance>> Load(const std::filesystem::path& file,
                                                              const core::Scene& scene);
  explicit ScriptedGuidance(std::vector<Step> steps, std::string file = {})
      : steps_(std::move(steps)), file_(std::move(file)) {}

  std::string Name() const override { return "scripted"; }
  std::vector<std::pair<std::string, std::string>> Parameters() const override;
  Decision Next(const Observation& observation) override;

 private:
  std::vector<Step> steps_;
  std::string file_;
  size_t next_ = 0;
};

}  // namespace gf::worker::guidance

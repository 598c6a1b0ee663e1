// NoGuidance: "reach for the goal now", at once: Guided-RTC degrades to plain kinodynamic planning
// (the paper's RRT and KPIECE baselines).
#pragma once

#include <worker/guidance/guidance_source.h>

namespace gf::worker::guidance {

class NoGuidance : public GuidanceSource {
 public:
  std::string Name() const override { return "none"; }
  std::vector<std::pair<std::string, std::string>> Parameters() const override { return {}; }
  Decision Next(const Observation&) override {
    return {core::HighLevelAction::Reach(), 0.0, "no guidance"};
  }
};

}  // namespace gf::worker::guidance

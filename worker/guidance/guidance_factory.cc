#include <worker/guidance/corridor_clearing.h>
#include <worker/guidance/guidance_factory.h>
#include <worker/guidance/heuristic_guidance.h>
#include <worker/guidance/namo_guidance.h>
#include <worker/guidance/no_guidance.h>
#include <worker/guidance/scripted_guidance.h>
#include <worker/guidance/synthetic_operator.h>

namespace gf::worker::guidance {

core::Result<std::unique_ptr<GuidanceSource>> MakeGuidance(const std::string& spec,
                                                           const core::Scene& scene,
                                                           uint64_t seed) {
  if (spec == "none") return std::unique_ptr<GuidanceSource>(std::make_unique<NoGuidance>());
  if (spec == "heuristic")
    return std::unique_ptr<GuidanceSource>(std::make_unique<HeuristicGuidance>(seed));
  if (spec == "corridor")
    return std::unique_ptr<GuidanceSource>(std::make_unique<CorridorClearing>());
  if (spec == "namo") return std::unique_ptr<GuidanceSource>(std::make_unique<NamoGuidance>());
  if (spec == "synthetic")
    return std::unique_ptr<GuidanceSource>(std::make_unique<SyntheticOperator>(seed));
  constexpr std::string_view kScripted = "scripted:";
  if (spec.starts_with(kScripted)) {
    auto scripted = ScriptedGuidance::Load(spec.substr(kScripted.size()), scene);
    if (!scripted.ok()) return scripted.status();
    return std::unique_ptr<GuidanceSource>(std::move(scripted).value());
  }
  return core::Status::Error("unknown guidance '" + spec + "'; expected one of " + kGuidanceNames);
}

}  // namespace gf::worker::guidance

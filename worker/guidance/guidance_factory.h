// MakeGuidance: a guidance source from its command-line name: none | heuristic | corridor | namo |
// synthetic | scripted:FILE. `seed` seeds the sources that draw random numbers.
#pragma once

#include <memory>
#include <string>

#include <core/scene.h>
#include <core/status.h>
#include <worker/guidance/guidance_source.h>

namespace gf::worker::guidance {

inline constexpr const char* kGuidanceNames =
    "none, heuristic, corridor, namo, synthetic, scripted:FILE";

core::Result<std::unique_ptr<GuidanceSource>> MakeGuidance(const std::string& spec,
                                                           const core::Scene& scene, uint64_t seed);

}  // namespace gf::worker::guidance

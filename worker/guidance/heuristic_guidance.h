// HeuristicGuidance: the paper's Algorithm 3. Probe the straight reach from the gripper to the goal
// (corridor.h); the first object the sweep meets is the blocker o_b (none: reach). Draw target
// centroids uniformly within +-0.3 m of o_b, at least 0.2 m from it, until one is valid - the
// object placed there touches no other object, stands on the shelf and is clear of the probe's
// sweep; after 200 draws, draw from the whole shelf; after 200 more, reach. Seeded.
//
// Two additions to the paper's version, which proposed 88 actions a run on average: a target is
// only proposed when the push has an approaching state clear of the shelf
// (geometry/approach_states.h: Guided-RTC would reject it at once otherwise), and never within 5 cm
// of a target that already failed for the same object.
#pragma once

#include <map>

#include <core/random.h>
#include <worker/guidance/guidance_source.h>

namespace gf::worker::guidance {

class HeuristicGuidance : public GuidanceSource {
 public:
  struct Options {
    double window_m = 0.3;
    double min_distance_m = 0.2;
    int draws_near = 200;
    int draws_anywhere = 200;
    double margin_m = 0.002;  // clearance from other objects and walls for a target
  };

  HeuristicGuidance(uint64_t seed, Options options) : options_(options), seed_(seed), rng_(seed) {}
  explicit HeuristicGuidance(uint64_t seed) : HeuristicGuidance(seed, Options{}) {}

  std::string Name() const override { return "heuristic"; }
  std::vector<std::pair<std::string, std::string>> Parameters() const override;
  Decision Next(const Observation& observation) override;

 private:
  Options options_;
  uint64_t seed_;
  core::Rng rng_;
  std::optional<std::pair<size_t, core::Vec2>> last_;  // the previous proposal
  std::map<size_t, std::vector<core::Vec2>> failed_;   // failed targets per object
};

}  // namespace gf::worker::guidance

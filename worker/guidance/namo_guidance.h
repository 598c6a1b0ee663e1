// NamoGuidance: NAMO (Stilman et al.) adapted to pushing, as in the paper: plan backwards.
//
// 1. The robot's straight reach to the goal is planned as if movable objects were not there; its
//    swept volume is V, and every object it meets goes into a queue.
// 2. For each queued object, find the nearest placement outside the accumulated swept volume (V and
//    the sweeps of every push planned so far), touching nothing and on the shelf, and the straight
//    push that takes it there: the robot from behind the object (the forward approaching state) to
//    the placement. Objects that this push's sweep meets must move first: they are queued, and the
//    sweep is added to the accumulated volume.
// 3. The pushes are executed in reverse planning order (the last object planned is moved first).
//
// When an action fails, it replans from the new state. NAMO fails when some object has no placement
// left outside the accumulated volume - in the paper's cluttered shelf, every time. It then
// reaches, and says in the decision's note how and where it failed: which object, how large the
// accumulated volume had grown, how deep the recursion went.
#pragma once

#include <deque>

#include <worker/guidance/guidance_source.h>

namespace gf::worker::guidance {

class NamoGuidance : public GuidanceSource {
 public:
  struct Options {
    double search_radius_m = 0.45;  // placements are searched this far from the object
    double ring_step_m = 0.02;
    int directions = 24;
    double margin_m = 0.003;
    int max_objects = 30;  // bound on the recursion: objects planned in one NAMO plan
    int max_replans = 10;
  };

  explicit NamoGuidance(Options options) : options_(options) {}
  NamoGuidance() : NamoGuidance(Options{}) {}

  std::string Name() const override { return "namo"; }
  std::vector<std::pair<std::string, std::string>> Parameters() const override;
  Decision Next(const Observation& observation) override;

  // The reason of the last planning failure, empty if none.
  const std::string& last_failure() const { return last_failure_; }

 private:
  // Plans from `obs`; returns false (and sets last_failure_) when NAMO fails.
  bool Plan(const Observation& obs);

  Options options_;
  std::deque<core::HighLevelAction> plan_;
  int replans_ = 0;
  std::string last_failure_;
};

}  // namespace gf::worker::guidance

// ClockOffsets: how far each worker's clock is from the orchestrator's, measured from what it
// sends. A sample stamped `stamp_ns` on the worker's clock and arriving at `arrival_ns` on ours
// says offset >= stamp - arrival (its delay only lowers the difference, and a sample kept in a
// writer's history and delivered late lowers it by its age), so the best measure is the largest
// difference seen since the worker process joined. Nothing depends on it: deadlines, the queue's
// order and the record use the orchestrator's clock alone (docs/deployment.md, "Clocks"); it is
// recorded (workers.clock_offset_s) and warned about so that a fleet manager can fix the clocks.
// Not thread-safe: the Fleet calls it under its lock.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace gf::orchestrator {

class ClockOffsets {
 public:
  // A worker process joined: what was measured of its predecessor goes.
  void Forget(const std::string& robot_id) { workers_.erase(robot_id); }

  // Takes a sample's stamp and arrival. Returns the measure, in seconds, once kMinSamples have
  // come (the first sample after a join is often one kept in a writer's history, old by seconds:
  // a rejoin after a cut link), and again whenever it grows by more than kStepS.
  std::optional<double> Observe(const std::string& robot_id, int64_t stamp_ns, int64_t arrival_ns) {
    const double offset_s = static_cast<double>(stamp_ns - arrival_ns) / 1e9;
    auto [it, first] = workers_.try_emplace(robot_id);
    Measure& m = it->second;
    ++m.samples;
    if (first || offset_s > m.best_s) m.best_s = offset_s;
    if (m.samples < kMinSamples) return std::nullopt;
    if (m.reported && m.best_s <= m.reported_s + kStepS) return std::nullopt;
    m.reported = true;
    m.reported_s = m.best_s;
    return m.reported_s;
  }

  // Whether to warn now about `robot_id`'s clock: once per process, once measured, when it is
  // more than kWarnS off.
  bool ShouldWarn(const std::string& robot_id) {
    auto it = workers_.find(robot_id);
    if (it == workers_.end() || it->second.warned || !it->second.reported) return false;
    const double off = it->second.reported_s;
    if (off < kWarnS && off > -kWarnS) return false;
    it->second.warned = true;
    return true;
  }

  // The last measure returned by Observe; nullopt before.
  std::optional<double> Of(const std::string& robot_id) const {
    auto it = workers_.find(robot_id);
    if (it == workers_.end() || !it->second.reported) return std::nullopt;
    return it->second.reported_s;
  }

  static constexpr double kStepS = 0.05;
  static constexpr double kWarnS = 1.0;
  static constexpr int kMinSamples = 3;

 private:
  struct Measure {
    double best_s = 0.0;  // the largest stamp - arrival so far
    int samples = 0;
    bool reported = false;
    double reported_s = 0.0;
    bool warned = false;
  };
  std::map<std::string, Measure> workers_;
};

}  // namespace gf::orchestrator

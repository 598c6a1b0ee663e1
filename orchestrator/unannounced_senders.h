// UnannouncedSenders: robots heard from (a status report) before their announcement. DDS orders
// samples within a topic, never across topics: an orchestrator that starts after its workers is
// often handed a worker's kept status before its kept announcement, and that is no intrusion. So
// a report from a robot the fleet does not know is held for a grace period; the robot's
// announcement clears it, and a robot still unannounced after the grace is refused then, once
// (Fleet counts it as "unknown_robot"). At most kCapacity robots are held: beyond that a report
// is refused at once, so that a flood of invented robot ids costs nothing and is still counted.
// What is held is only the robot's name: its report was a snapshot the worker sends again, and
// its announcement makes it alive and idle whatever it reported before.
// Not thread-safe: the Fleet calls it under its lock.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace gf::orchestrator {

class UnannouncedSenders {
 public:
  static constexpr int64_t kGraceNs = 10'000'000'000;  // 10 s: discovery, with room
  static constexpr size_t kCapacity = 64;

  // A report from `robot_id`, which has not announced itself, arrived at `now_ns`. True when it
  // is held (or already was); false when there is no room and it is to be refused now.
  bool Hold(const std::string& robot_id, int64_t now_ns) {
    if (first_heard_ns_.count(robot_id) != 0) return true;
    if (first_heard_ns_.size() >= kCapacity) return false;
    first_heard_ns_.emplace(robot_id, now_ns);
    return true;
  }

  // `robot_id` announced itself: whatever it sent before was no intrusion.
  void Announced(const std::string& robot_id) { first_heard_ns_.erase(robot_id); }

  // The robots held longer than the grace without announcing themselves, in id order; they are
  // no longer held (each is returned once).
  std::vector<std::string> Expired(int64_t now_ns) {
    std::vector<std::string> expired;
    for (auto it = first_heard_ns_.begin(); it != first_heard_ns_.end();) {
      if (now_ns - it->second >= kGraceNs) {
        expired.push_back(it->first);
        it = first_heard_ns_.erase(it);
      } else {
        ++it;
      }
    }
    return expired;
  }

 private:
  std::map<std::string, int64_t> first_heard_ns_;
};

}  // namespace gf::orchestrator

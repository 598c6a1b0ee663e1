// WrittenRequests: the per-request instances a bus has written and not yet retired, and the slot
// each one's instance is keyed by.
//
// Requests, answers and withdrawals are about one request each, and their instances live until
// they are unregistered: a writer's history keeps the latest sample of each (requests and answers
// are transient-local) and readers keep a record of each. Cyclone DDS 0.10 also keeps some 160
// bytes for every distinct key it has ever seen, unregistered or not, for as long as the process
// is on the domain (eclipse-cyclonedds/cyclonedds#1703; bench/wire-instances measures it), so a
// key per request id grew a 1000-robot orchestrator by 1 MiB a minute. So these topics are keyed by
// (robot, slot) instead (idl/guidefleet.idl): a bus gives each request it writes about a robot a
// slot of that robot's, free while the request is unretired, and the same keys come back again and
// again. Slots are taken round-robin, so that a slot is used again only after kSlots requests of
// that robot: a reader keeping the latest sample per instance has long taken the previous one.
//
// A bus records here what it wrote, by request id and the robot the request is about, and takes
// the entries back when its owner retires them (Bus::Retire and Bus::RetireFor), to unregister
// them. Thread-safe.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <idl/messages.h>

namespace gf::idl {

// The messages about one request (idl/guidefleet.idl): an instance per unretired request, which a
// bus records here when it writes one.
template <typename T>
constexpr bool kKeyedByRequest =
    std::is_same_v<T, GuidanceRequest> || std::is_same_v<T, GuidanceAnswer> ||
    std::is_same_v<T, RequestWithdrawal>;

// What was written for one request: the topics (a bit mask, 0: nothing recorded), the robot and
// the slot its instances are keyed by.
struct Written {
  uint32_t topics = 0;
  std::string robot_id;
  uint16_t slot = 0;
};

class WrittenRequests {
 public:
  // Slots a robot's requests go round. A robot with more unretired requests than this (none has
  // more than three) gets slots above, one per request, up to 65535.
  static constexpr uint16_t kSlots = 16;

  // `request_id`, about `robot_id`, is written on the topic numbered `topic` (below 32). Returns
  // the slot its instance is keyed by: a free one of the robot's for a request not recorded yet,
  // else the one it was given then.
  uint16_t Add(const std::string& request_id, const std::string& robot_id, unsigned topic) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = entries_.find(request_id);
    if (it == entries_.end()) {
      Robot& robot = robots_[robot_id];
      const uint16_t slot = robot.Take();
      robot.requests.insert(request_id);
      it = entries_.emplace(request_id, Written{0, robot_id, slot}).first;
    }
    it->second.topics |= 1u << topic;
    return it->second.slot;
  }

  // What was written for `request_id` (topics 0 when nothing, or it is retired already). It is no
  // longer recorded, and its slot is free again.
  Written Take(const std::string& request_id) {
    std::lock_guard<std::mutex> lock(mutex_);
    return TakeLocked(request_id);
  }

  // Every request about `robot_id` still recorded, with what was written; none is recorded
  // afterwards.
  std::vector<std::pair<std::string, Written>> TakeFor(const std::string& robot_id) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::pair<std::string, Written>> taken;
    auto robot = robots_.find(robot_id);
    if (robot == robots_.end()) return taken;
    const std::set<std::string> ids = robot->second.requests;
    for (const std::string& id : ids) taken.emplace_back(id, TakeLocked(id));
    return taken;
  }

  size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return entries_.size();
  }

 private:
  // A robot's unretired requests and its slots.
  struct Robot {
    std::set<std::string> requests;
    std::array<bool, kSlots> in_use{};
    uint16_t next = 0;         // where the round of kSlots goes on
    std::set<uint16_t> above;  // slots above kSlots in use
    // A free slot: the next in the round that is free, else the lowest free one above.
    uint16_t Take() {
      for (uint16_t k = 0; k < kSlots; ++k) {
        const uint16_t slot = static_cast<uint16_t>((next + k) % kSlots);
        if (!in_use[slot]) {
          in_use[slot] = true;
          next = static_cast<uint16_t>((slot + 1) % kSlots);
          return slot;
        }
      }
      uint16_t slot = kSlots;
      while (above.count(slot) != 0 && slot < UINT16_MAX) ++slot;
      above.insert(slot);
      return slot;
    }
    void Free(uint16_t slot) {
      if (slot < kSlots) {
        in_use[slot] = false;
      } else {
        above.erase(slot);
      }
    }
  };

  Written TakeLocked(const std::string& request_id) {
    auto it = entries_.find(request_id);
    if (it == entries_.end()) return {};
    Written written = std::move(it->second);
    entries_.erase(it);
    auto robot = robots_.find(written.robot_id);
    robot->second.requests.erase(request_id);
    robot->second.Free(written.slot);
    // A robot with nothing unretired keeps its round (a few bytes), so that its next request does
    // not take the slot its last one just left.
    return written;
  }

  mutable std::mutex mutex_;
  std::map<std::string, Written> entries_;
  std::map<std::string, Robot> robots_;
};

}  // namespace gf::idl

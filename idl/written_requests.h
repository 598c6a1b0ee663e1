// WrittenRequests: the request-keyed instances a bus has written and not yet retired - requests,
// answers and withdrawals are keyed by request id (idl/guidefleet.idl), so every request makes an
// instance of its own, which a writer's history (they are transient-local) and its readers keep
// until it is unregistered. A bus records here what it wrote, by request id and the robot the
// request is about, and takes the entries back when its owner retires them (Bus::Retire and
// Bus::RetireFor), to unregister them. Thread-safe.
#pragma once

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

// The messages keyed by request id (idl/guidefleet.idl): an instance per request, which a bus
// records here when it writes one.
template <typename T>
constexpr bool kKeyedByRequest =
    std::is_same_v<T, GuidanceRequest> || std::is_same_v<T, GuidanceAnswer> ||
    std::is_same_v<T, RequestWithdrawal>;

class WrittenRequests {
 public:
  // `request_id`, about `robot_id`, was written on the topic numbered `topic` (below 32).
  void Add(const std::string& request_id, const std::string& robot_id, unsigned topic) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto [it, added] = entries_.try_emplace(request_id, Entry{robot_id, 0});
    it->second.topics |= 1u << topic;
    if (added) by_robot_[robot_id].insert(request_id);
  }

  // The topics (a bit mask) on which `request_id` was written; 0 when it was not, or is retired
  // already. It is no longer recorded.
  uint32_t Take(const std::string& request_id) {
    std::lock_guard<std::mutex> lock(mutex_);
    return TakeLocked(request_id);
  }

  // Every request about `robot_id` still recorded, with its topics; none is recorded afterwards.
  std::vector<std::pair<std::string, uint32_t>> TakeFor(const std::string& robot_id) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::pair<std::string, uint32_t>> taken;
    auto robot = by_robot_.find(robot_id);
    if (robot == by_robot_.end()) return taken;
    const std::set<std::string> ids = robot->second;
    for (const std::string& id : ids) taken.emplace_back(id, TakeLocked(id));
    return taken;
  }

  size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return entries_.size();
  }

 private:
  struct Entry {
    std::string robot_id;
    uint32_t topics = 0;
  };

  uint32_t TakeLocked(const std::string& request_id) {
    auto it = entries_.find(request_id);
    if (it == entries_.end()) return 0;
    const uint32_t topics = it->second.topics;
    auto robot = by_robot_.find(it->second.robot_id);
    robot->second.erase(request_id);
    if (robot->second.empty()) by_robot_.erase(robot);
    entries_.erase(it);
    return topics;
  }

  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;
  std::map<std::string, std::set<std::string>> by_robot_;
};

}  // namespace gf::idl

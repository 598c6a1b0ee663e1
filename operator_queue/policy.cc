#include <algorithm>
#include <string_view>
#include <tuple>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <operator_queue/policy.h>

namespace gf::operator_queue {
namespace {

constexpr std::pair<Policy, std::string_view> kNames[] = {
    {Policy::kFifo, "fifo"},
    {Policy::kLeastSlack, "least-slack"},
    {Policy::kShortestService, "shortest-service"},
    {Policy::kRobotRoundRobin, "robot-rr"},
};

bool Older(const Request& a, const Request& b) {
  return std::tie(a.created_ns, a.request_id) < std::tie(b.created_ns, b.request_id);
}

// Sorts by `key` (smallest first), ties by age.
template <typename Key>
void SortBy(std::vector<Request>& requests, Key key) {
  std::sort(requests.begin(), requests.end(), [&](const Request& a, const Request& b) {
    const double ka = key(a), kb = key(b);
    return ka != kb ? ka < kb : Older(a, b);
  });
}

double ExpectedService(const PolicyContext& c, const std::string& robot) {
  auto it = c.expected_service_s.find(robot);
  return it == c.expected_service_s.end() ? c.default_service_s : it->second;
}

// Round robin: each robot's k-th oldest request forms round k; rounds in order; within a round the
// robots follow robot id order, starting with the first robot after the one served last.
void OrderRoundRobin(const PolicyContext& c, std::vector<Request>& requests) {
  std::sort(requests.begin(), requests.end(), Older);
  std::map<std::string, int> seen;
  std::vector<std::tuple<int, bool, std::string, size_t>> keys;  // round, wraps, robot, index
  for (size_t i = 0; i < requests.size(); ++i) {
    const std::string& robot = requests[i].robot_id;
    const bool wraps = !c.last_served_robot.empty() && robot <= c.last_served_robot;
    keys.emplace_back(seen[robot]++, wraps, robot, i);
  }
  std::sort(keys.begin(), keys.end());
  std::vector<Request> ordered;
  ordered.reserve(requests.size());
  for (const auto& key : keys) ordered.push_back(std::move(requests[std::get<3>(key)]));
  requests = std::move(ordered);
}

}  // namespace

std::string_view PolicyName(Policy p) {
  for (const auto& [policy, name] : kNames) {
    if (policy == p) return name;
  }
  return "?";
}

std::optional<Policy> ParsePolicy(std::string_view name) {
  for (const auto& [policy, n] : kNames) {
    if (n == name) return policy;
  }
  return std::nullopt;
}

std::string PolicyNames() {
  std::vector<std::string_view> names;
  for (const auto& [policy, name] : kNames) names.push_back(name);
  return fmt::format("{}", fmt::join(names, ", "));
}

void Order(Policy policy, const PolicyContext& c, std::vector<Request>& requests) {
  switch (policy) {
    case Policy::kFifo:
      std::sort(requests.begin(), requests.end(), Older);
      break;
    case Policy::kLeastSlack:
      SortBy(requests, [&](const Request& r) { return r.slack_s(c.now_ns); });
      break;
    case Policy::kShortestService:
      SortBy(requests, [&](const Request& r) { return ExpectedService(c, r.robot_id); });
      break;
    case Policy::kRobotRoundRobin:
      OrderRoundRobin(c, requests);
      break;
  }
  // Robots waiting first, then look-aheads, then what an operator deferred.
  std::stable_sort(requests.begin(), requests.end(), [](const Request& a, const Request& b) {
    auto group = [](const Request& r) { return r.deferred ? 2 : (r.ahead ? 1 : 0); };
    return group(a) < group(b);
  });
}

}  // namespace gf::operator_queue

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
  const int64_t pa = a.place_ns(), pb = b.place_ns();
  return std::tie(pa, a.request_id) < std::tie(pb, b.request_id);
}
bool OlderPtr(const Request* a, const Request* b) { return Older(*a, *b); }

double ExpectedService(const PolicyContext& c, const std::string& robot) {
  if (c.expected_service_s == nullptr) return c.default_service_s;
  auto it = c.expected_service_s->find(robot);
  return it == c.expected_service_s->end() ? c.default_service_s : it->second;
}

// Round robin: each robot's k-th oldest request forms round k; rounds in order; within a round the
// robots follow robot id order, starting with the first robot after the one served last.
void OrderRoundRobin(const PolicyContext& c, std::vector<const Request*>& requests) {
  std::sort(requests.begin(), requests.end(), OlderPtr);
  std::map<std::string_view, int> seen;
  std::vector<std::tuple<int, bool, std::string_view, size_t>> keys;  // round, wraps, robot, index
  keys.reserve(requests.size());
  for (size_t i = 0; i < requests.size(); ++i) {
    const std::string& robot = requests[i]->robot_id;
    const bool wraps = !c.last_served_robot.empty() && robot <= c.last_served_robot;
    keys.emplace_back(seen[robot]++, wraps, robot, i);
  }
  std::sort(keys.begin(), keys.end());
  std::vector<const Request*> ordered;
  ordered.reserve(requests.size());
  for (const auto& key : keys) ordered.push_back(requests[std::get<3>(key)]);
  requests = std::move(ordered);
}

int Group(const Request& r) { return r.deferred ? 2 : (r.ahead ? 1 : 0); }

// The order of a policy whose requests' places depend on each request alone (not round robin):
// group, then the policy's key, then age.
bool Before(Policy policy, const PolicyContext& c, const Request& a, const Request& b) {
  if (Group(a) != Group(b)) return Group(a) < Group(b);
  double ka = 0.0;
  double kb = 0.0;
  if (policy == Policy::kLeastSlack) {
    ka = a.slack_s(c.now_ns);
    kb = b.slack_s(c.now_ns);
  } else if (policy == Policy::kShortestService) {
    ka = ExpectedService(c, a.robot_id);
    kb = ExpectedService(c, b.robot_id);
  }
  return ka != kb ? ka < kb : Older(a, b);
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

void Order(Policy policy, const PolicyContext& c, std::vector<const Request*>& requests) {
  if (policy != Policy::kRobotRoundRobin) {
    std::sort(requests.begin(), requests.end(),
              [&](const Request* a, const Request* b) { return Before(policy, c, *a, *b); });
    return;
  }
  OrderRoundRobin(c, requests);
  // Robots waiting first, then look-aheads, then what an operator deferred.
  std::stable_sort(requests.begin(), requests.end(),
                   [](const Request* a, const Request* b) { return Group(*a) < Group(*b); });
}

const Request* First(Policy policy, const PolicyContext& c,
                     const std::vector<const Request*>& requests) {
  if (requests.empty()) return nullptr;
  if (policy == Policy::kRobotRoundRobin) {
    std::vector<const Request*> ordered = requests;
    Order(policy, c, ordered);
    return ordered.front();
  }
  return *std::min_element(
      requests.begin(), requests.end(),
      [&](const Request* a, const Request* b) { return Before(policy, c, *a, *b); });
}

void Order(Policy policy, const PolicyContext& c, std::vector<Request>& requests) {
  std::vector<const Request*> order;
  order.reserve(requests.size());
  for (const Request& r : requests) order.push_back(&r);
  Order(policy, c, order);
  std::vector<Request> ordered;
  ordered.reserve(requests.size());
  for (const Request* r : order) ordered.push_back(*r);
  requests = std::move(ordered);
}

}  // namespace gf::operator_queue

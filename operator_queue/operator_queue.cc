#include <algorithm>
#include <numeric>

#include <operator_queue/operator_queue.h>

namespace gf::operator_queue {
namespace {

constexpr size_t kServiceMemory = 5;  // answers per robot that shortest-service averages

double Mean(const std::deque<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

}  // namespace

core::Status OperatorQueue::Add(Request request) {
  if (request.request_id.empty()) return core::Status::Error("a request needs an id");
  if (requests_.count(request.request_id) != 0) {
    return core::Status::Error("request " + request.request_id + " is already queued");
  }
  request.state = RequestState::kPending;
  const std::string id = request.request_id;
  requests_.emplace(id, std::move(request));
  return core::Status::Ok();
}

void OperatorQueue::Close(Request& r, RequestState state, std::string reason, int64_t now_ns) {
  r.state = state;
  r.end_reason = std::move(reason);
  r.ended_ns = now_ns;
}

void OperatorQueue::Release(Request& r) {
  r.state = r.shown_ns != 0 ? RequestState::kShown : RequestState::kPending;
  r.operator_id.clear();
}

void OperatorQueue::Advance(int64_t now_ns) {
  std::erase_if(requests_, [&](const auto& kv) {
    return !kv.second.open() && now_ns - kv.second.ended_ns > kKeepClosed_ns;
  });
  for (auto& [id, r] : requests_) {
    if (!r.open()) continue;
    if (r.deadline_ns != 0 && now_ns >= r.deadline_ns) {
      Close(r, RequestState::kExpired, "the robot's time ran out", now_ns);
      expired_.push_back(id);
    } else if (r.state == RequestState::kClaimed &&
               now_ns - r.renewed_ns >= options_.claim_timeout_ns) {
      Release(r);
    }
  }
}

PolicyContext OperatorQueue::Context(int64_t now_ns) const {
  PolicyContext c;
  c.now_ns = now_ns;
  c.last_served_robot = last_served_robot_;
  std::deque<double> all;
  for (const auto& [robot, times] : service_s_) {
    c.expected_service_s[robot] = Mean(times);
    all.insert(all.end(), times.begin(), times.end());
  }
  c.default_service_s = all.empty() ? options_.prior_service_s : Mean(all);
  return c;
}

std::vector<Request> OperatorQueue::Open(int64_t now_ns) {
  Advance(now_ns);
  std::vector<Request> open;
  for (const auto& [id, r] : requests_) {
    if (r.open()) open.push_back(r);
  }
  Order(options_.policy, Context(now_ns), open);
  return open;
}

std::vector<Request> OperatorQueue::Claimable(int64_t now_ns) {
  std::vector<Request> open = Open(now_ns);
  std::erase_if(open, [](const Request& r) { return !r.claimable(); });
  return open;
}

std::optional<Request> OperatorQueue::Head(int64_t now_ns) {
  std::vector<Request> claimable = Claimable(now_ns);
  if (claimable.empty()) return std::nullopt;
  return claimable.front();
}

bool OperatorQueue::MarkShown(const std::string& request_id, int64_t now_ns) {
  Advance(now_ns);
  auto it = requests_.find(request_id);
  if (it == requests_.end() || !it->second.open() || it->second.shown_ns != 0) return false;
  it->second.shown_ns = now_ns;
  if (it->second.state == RequestState::kPending) it->second.state = RequestState::kShown;
  return true;
}

core::Status OperatorQueue::Refusal(const Request& r) const {
  switch (r.state) {
    case RequestState::kClaimed:
      return core::Status::Error("request " + r.request_id + " is being answered by " +
                                 r.operator_id);
    case RequestState::kAnswered:
      return core::Status::Error("request " + r.request_id + " is already answered");
    case RequestState::kWithdrawn:
      return core::Status::Error("request " + r.request_id + " was withdrawn: " + r.end_reason);
    case RequestState::kExpired:
      return core::Status::Error("request " + r.request_id + " expired: " + r.end_reason);
    case RequestState::kPending:
    case RequestState::kShown:
      return core::Status::Error("request " + r.request_id + " is not claimed");
  }
  return core::Status::Error("request " + r.request_id + ": unknown state");
}

core::Result<Request> OperatorQueue::Claim(const std::string& request_id,
                                           const std::string& operator_id, int64_t now_ns) {
  Advance(now_ns);
  auto it = requests_.find(request_id);
  if (it == requests_.end()) return core::Status::Error("no request " + request_id);
  Request& r = it->second;
  const bool renewal = r.state == RequestState::kClaimed && r.operator_id == operator_id;
  if (!r.claimable() && !renewal) return Refusal(r);
  if (!renewal) {
    r.state = RequestState::kClaimed;
    r.operator_id = operator_id;
    r.deferred = false;
    r.claimed_ns = now_ns;
  }
  r.renewed_ns = now_ns;
  return r;
}

core::Status OperatorQueue::Defer(const std::string& request_id, const std::string& operator_id,
                                  int64_t now_ns) {
  Advance(now_ns);
  auto it = requests_.find(request_id);
  if (it == requests_.end()) return core::Status::Error("no request " + request_id);
  Request& r = it->second;
  const bool mine = r.state == RequestState::kClaimed && r.operator_id == operator_id;
  if (!mine && !r.claimable()) return Refusal(r);
  Release(r);
  r.deferred = true;
  return core::Status::Ok();
}

core::Result<Request> OperatorQueue::Answer(const std::string& request_id,
                                            const std::string& operator_id, int64_t now_ns) {
  Advance(now_ns);
  auto it = requests_.find(request_id);
  if (it == requests_.end()) return core::Status::Error("no request " + request_id);
  Request& r = it->second;
  if (r.state != RequestState::kClaimed || r.operator_id != operator_id) return Refusal(r);
  Close(r, RequestState::kAnswered, "answered by " + operator_id, now_ns);
  std::deque<double>& times = service_s_[r.robot_id];
  times.push_back(static_cast<double>(now_ns - r.claimed_ns) * 1e-9);
  if (times.size() > kServiceMemory) times.pop_front();
  last_served_robot_ = r.robot_id;
  return r;
}

bool OperatorQueue::Withdraw(const std::string& request_id, const std::string& reason,
                             int64_t now_ns) {
  auto it = requests_.find(request_id);
  if (it == requests_.end() || !it->second.open()) return false;
  Close(it->second, RequestState::kWithdrawn, reason, now_ns);
  return true;
}

int OperatorQueue::Needed(const std::string& robot_id) {
  int changed = 0;
  for (auto& [id, r] : requests_) {
    if (r.robot_id == robot_id && r.open() && r.ahead) {
      r.ahead = false;
      ++changed;
    }
  }
  return changed;
}

std::vector<std::string> OperatorQueue::WithdrawRobot(const std::string& robot_id,
                                                      const std::string& reason, int64_t now_ns) {
  std::vector<std::string> ids;
  for (auto& [id, r] : requests_) {
    if (r.robot_id == robot_id && Withdraw(id, reason, now_ns)) ids.push_back(id);
  }
  return ids;
}

std::vector<std::string> OperatorQueue::TakeExpired() {
  std::vector<std::string> out;
  out.swap(expired_);
  return out;
}

std::vector<Request> OperatorQueue::RecentlyClosed(int64_t now_ns, int64_t window_ns) {
  Advance(now_ns);
  std::vector<Request> closed;
  for (const auto& [id, r] : requests_) {
    if (!r.open() && now_ns - r.ended_ns <= window_ns) closed.push_back(r);
  }
  std::sort(closed.begin(), closed.end(), [](const Request& a, const Request& b) {
    return a.ended_ns != b.ended_ns ? a.ended_ns > b.ended_ns : a.request_id < b.request_id;
  });
  return closed;
}

std::optional<Request> OperatorQueue::Find(const std::string& request_id) const {
  auto it = requests_.find(request_id);
  if (it == requests_.end()) return std::nullopt;
  return it->second;
}

size_t OperatorQueue::open() const {
  return static_cast<size_t>(std::count_if(requests_.begin(), requests_.end(),
                                           [](const auto& kv) { return kv.second.open(); }));
}

}  // namespace gf::operator_queue

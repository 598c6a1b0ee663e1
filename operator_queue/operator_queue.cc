#include <algorithm>

#include <operator_queue/operator_queue.h>

namespace gf::operator_queue {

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

void OperatorQueue::ExpireClaims(int64_t now_ns) {
  for (auto& [id, r] : requests_) {
    if (r.state == RequestState::kClaimed && now_ns - r.claimed_ns >= claim_timeout_ns_) {
      r.state = RequestState::kPending;
      r.operator_id.clear();
    }
  }
}

std::vector<Request> OperatorQueue::Pending(int64_t now_ns) {
  ExpireClaims(now_ns);
  std::vector<Request> pending;
  for (const auto& [id, r] : requests_) {
    if (r.state == RequestState::kPending) pending.push_back(r);
  }
  std::stable_sort(pending.begin(), pending.end(), [](const Request& a, const Request& b) {
    return a.created_ns != b.created_ns ? a.created_ns < b.created_ns : a.request_id < b.request_id;
  });
  return pending;
}

std::optional<Request> OperatorQueue::Head(int64_t now_ns) {
  std::vector<Request> pending = Pending(now_ns);
  if (pending.empty()) return std::nullopt;
  return pending.front();
}

core::Result<Request> OperatorQueue::Claim(const std::string& request_id,
                                           const std::string& operator_id, int64_t now_ns) {
  ExpireClaims(now_ns);
  auto it = requests_.find(request_id);
  if (it == requests_.end()) return core::Status::Error("no request " + request_id);
  Request& r = it->second;
  switch (r.state) {
    case RequestState::kPending:
      r.state = RequestState::kClaimed;
      r.operator_id = operator_id;
      r.claimed_ns = now_ns;
      return r;
    case RequestState::kClaimed:
      return core::Status::Error("request " + request_id + " is being answered by " +
                                 r.operator_id);
    case RequestState::kAnswered:
      return core::Status::Error("request " + request_id + " is already answered");
    case RequestState::kWithdrawn:
      return core::Status::Error("request " + request_id + " was withdrawn: " + r.withdraw_reason);
  }
  return core::Status::Error("request " + request_id + ": unknown state");
}

core::Result<Request> OperatorQueue::Answer(const std::string& request_id,
                                            const std::string& operator_id, int64_t now_ns) {
  ExpireClaims(now_ns);
  auto it = requests_.find(request_id);
  if (it == requests_.end()) return core::Status::Error("no request " + request_id);
  Request& r = it->second;
  if (r.state == RequestState::kAnswered)
    return core::Status::Error("request " + request_id + " is already answered");
  if (r.state == RequestState::kWithdrawn) {
    return core::Status::Error("request " + request_id + " was withdrawn: " + r.withdraw_reason);
  }
  if (r.state != RequestState::kClaimed || r.operator_id != operator_id) {
    return core::Status::Error("request " + request_id + " is not claimed by " + operator_id);
  }
  r.state = RequestState::kAnswered;
  return r;
}

bool OperatorQueue::Withdraw(const std::string& request_id, const std::string& reason) {
  auto it = requests_.find(request_id);
  if (it == requests_.end()) return false;
  Request& r = it->second;
  if (r.state == RequestState::kAnswered || r.state == RequestState::kWithdrawn) return false;
  r.state = RequestState::kWithdrawn;
  r.withdraw_reason = reason;
  return true;
}

std::vector<std::string> OperatorQueue::WithdrawRobot(const std::string& robot_id,
                                                      const std::string& reason) {
  std::vector<std::string> ids;
  for (auto& [id, r] : requests_) {
    if (r.robot_id == robot_id && Withdraw(id, reason)) ids.push_back(id);
  }
  return ids;
}

std::optional<Request> OperatorQueue::Find(const std::string& request_id) const {
  auto it = requests_.find(request_id);
  if (it == requests_.end()) return std::nullopt;
  return it->second;
}

size_t OperatorQueue::open() const {
  return static_cast<size_t>(std::count_if(requests_.begin(), requests_.end(), [](const auto& kv) {
    return kv.second.state == RequestState::kPending || kv.second.state == RequestState::kClaimed;
  }));
}

}  // namespace gf::operator_queue

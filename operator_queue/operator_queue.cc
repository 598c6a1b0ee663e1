#include <algorithm>
#include <numeric>

#include <operator_queue/operator_queue.h>

namespace gf::operator_queue {
namespace {

constexpr size_t kServiceMemory = 5;           // answers per robot that shortest-service averages
constexpr size_t kMaxUnansweredClaims = 4096;  // kept until TakeUnansweredClaims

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
  request.arrival = ++arrivals_;
  const std::string id = request.request_id;
  const auto added = requests_.emplace(id, std::move(request)).first;
  open_.emplace(id, &added->second);
  return core::Status::Ok();
}

void OperatorQueue::Close(Request& r, RequestState state, std::string reason, int64_t now_ns) {
  if (state != RequestState::kAnswered)
    EndClaim(r, now_ns, state == RequestState::kExpired ? "expired" : "withdrawn");
  // Kept for kKeepClosed_ns to say why it left, not to be drawn again: its observation (kilobytes
  // each, thousands of requests in ten minutes of a large fleet) goes.
  std::string().swap(r.observation_json);
  r.state = state;
  r.end_reason = std::move(reason);
  r.ended_ns = now_ns;
  open_.erase(r.request_id);
  closed_by_end_.emplace(now_ns, r.request_id);
}

void OperatorQueue::EndClaim(const Request& r, int64_t now_ns, const char* why) {
  if (r.state != RequestState::kClaimed) return;
  // Bounded for an owner that never takes them (the fleet's router takes them after every call).
  if (unanswered_claims_.size() >= kMaxUnansweredClaims)
    unanswered_claims_.erase(unanswered_claims_.begin());
  unanswered_claims_.push_back({r.request_id, r.operator_id, r.claimed_ns, now_ns, why});
}

void OperatorQueue::Release(Request& r, int64_t now_ns, const char* why) {
  EndClaim(r, now_ns, why);
  r.state = r.shown_ns != 0 ? RequestState::kShown : RequestState::kPending;
  r.operator_id.clear();
}

void OperatorQueue::Advance(int64_t now_ns) {
  while (!closed_by_end_.empty() && now_ns - closed_by_end_.begin()->first > kKeepClosed_ns) {
    requests_.erase(closed_by_end_.begin()->second);
    closed_by_end_.erase(closed_by_end_.begin());
  }
  std::vector<Request*> expiring;
  for (const auto& [id, open] : open_) {
    Request& r = *open;
    if (r.deadline_ns != 0 && now_ns >= r.deadline_ns) {
      expiring.push_back(&r);
    } else if (r.state == RequestState::kClaimed &&
               now_ns - r.renewed_ns >= options_.claim_timeout_ns) {
      Release(r, now_ns, "lapsed");
    }
  }
  for (Request* r : expiring) {
    Close(*r, RequestState::kExpired, "the robot's time ran out", now_ns);
    expired_.push_back(r->request_id);
  }
}

PolicyContext OperatorQueue::Context(int64_t now_ns) const {
  PolicyContext c;
  c.now_ns = now_ns;
  c.last_served_robot = last_served_robot_;
  c.expected_service_s = &expected_service_s_;
  c.default_service_s = remembered_service_ == 0
                            ? options_.prior_service_s
                            : remembered_service_s_ / static_cast<double>(remembered_service_);
  return c;
}

std::vector<const Request*> OperatorQueue::OrderedOpen(int64_t now_ns) {
  Advance(now_ns);
  std::vector<const Request*> open;
  open.reserve(open_.size());
  for (const auto& [id, r] : open_) open.push_back(r);
  Order(options_.policy, Context(now_ns), open);
  return open;
}

std::vector<Request> OperatorQueue::Open(int64_t now_ns) {
  std::vector<Request> open;
  for (const Request* r : OrderedOpen(now_ns)) open.push_back(*r);
  return open;
}

std::vector<Request> OperatorQueue::Claimable(int64_t now_ns) {
  std::vector<Request> claimable;
  for (const Request* r : OrderedOpen(now_ns)) {
    if (r->claimable()) claimable.push_back(*r);
  }
  return claimable;
}

std::optional<Request> OperatorQueue::Head(int64_t now_ns) {
  if (options_.policy == Policy::kRobotRoundRobin) {
    // A round counts the robot's claimed requests too: order them all, then skip those.
    for (const Request* r : OrderedOpen(now_ns)) {
      if (r->claimable()) return *r;
    }
    return std::nullopt;
  }
  Advance(now_ns);
  std::vector<const Request*> claimable;
  for (const auto& [id, r] : open_) {
    if (r->claimable()) claimable.push_back(r);
  }
  const Request* first = First(options_.policy, Context(now_ns), claimable);
  if (first == nullptr) return std::nullopt;
  return *first;
}

QueueView OperatorQueue::View(int64_t now_ns, const QueueQuery& query) {
  QueueView view;
  view.now_ns = now_ns;
  size_t head = 0, claimed = 0;
  for (const Request* r : OrderedOpen(now_ns)) {
    ++view.counts.open;
    if (r->ahead) ++view.counts.ahead;
    if (r->claimable()) {
      ++view.counts.claimable;
      if (r->deferred) ++view.counts.deferred;
    } else {
      ++view.counts.claimed;
    }
    const bool chosen =
        r->claimable() ? head++ < query.head
                       : claimed++ < query.claimed || query.claimed_by.count(r->operator_id) != 0;
    if (chosen || r->request_id == query.include) view.requests.push_back(*r);
    if (query.arrived_since && r->arrival > *query.arrived_since)
      view.arrived.push_back(r->request_id);
  }
  std::sort(view.arrived.begin(), view.arrived.end(),
            [this](const std::string& a, const std::string& b) {
              return open_.at(a)->arrival < open_.at(b)->arrival;
            });
  view.arrivals = arrivals_;
  view.closed = RecentlyClosed(now_ns, query.closed_window_ns, query.closed);
  return view;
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
  return Unclaim(request_id, operator_id, now_ns, /*put_off=*/true);
}

core::Status OperatorQueue::GiveBack(const std::string& request_id, const std::string& operator_id,
                                     int64_t now_ns) {
  return Unclaim(request_id, operator_id, now_ns, /*put_off=*/false);
}

core::Status OperatorQueue::Unclaim(const std::string& request_id, const std::string& operator_id,
                                    int64_t now_ns, bool put_off) {
  Advance(now_ns);
  auto it = requests_.find(request_id);
  if (it == requests_.end()) return core::Status::Error("no request " + request_id);
  Request& r = it->second;
  const bool mine = r.state == RequestState::kClaimed && r.operator_id == operator_id;
  if (!mine && !r.claimable()) return Refusal(r);
  Release(r, now_ns, put_off ? "deferred" : "given_back");
  if (put_off) r.deferred = true;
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
  remembered_service_s_ += times.back();
  ++remembered_service_;
  if (times.size() > kServiceMemory) {
    remembered_service_s_ -= times.front();
    --remembered_service_;
    times.pop_front();
  }
  expected_service_s_[r.robot_id] = Mean(times);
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
  for (const auto& [id, r] : open_) {
    if (r->robot_id == robot_id && r->ahead) {
      r->ahead = false;
      ++changed;
    }
  }
  return changed;
}

std::vector<std::string> OperatorQueue::WithdrawRobot(const std::string& robot_id,
                                                      const std::string& reason, int64_t now_ns) {
  std::vector<std::string> ids;
  for (const auto& [id, r] : open_) {
    if (r->robot_id == robot_id) ids.push_back(id);
  }
  for (const std::string& id : ids) Withdraw(id, reason, now_ns);
  return ids;
}

std::vector<UnansweredClaim> OperatorQueue::TakeUnansweredClaims() {
  std::vector<UnansweredClaim> out;
  out.swap(unanswered_claims_);
  return out;
}

std::vector<std::string> OperatorQueue::TakeExpired() {
  std::vector<std::string> out;
  out.swap(expired_);
  return out;
}

std::vector<Request> OperatorQueue::RecentlyClosed(int64_t now_ns, int64_t window_ns,
                                                   size_t limit) {
  Advance(now_ns);
  std::vector<Request> closed;
  for (auto it = closed_by_end_.rbegin();
       it != closed_by_end_.rend() && now_ns - it->first <= window_ns && closed.size() < limit;
       ++it) {
    closed.push_back(requests_.at(it->second));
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

size_t OperatorQueue::open() const { return open_.size(); }

}  // namespace gf::operator_queue

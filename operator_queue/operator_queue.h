// OperatorQueue: the robots' requests for a high-level action, waiting for operators. Pure logic:
// time is passed in (ns), no threads, no I/O; not thread-safe (its owner locks).
//
// Requests follow the lifecycle in request.h. Several operators share the queue: an operator
// claims a request before answering it, only the claiming operator can answer it, and a request is
// answered at most once. A claim that sees no answer within `claim_timeout_ns` lapses and the
// request is offered again. A withdrawn or expired request leaves every view; Find() still tells
// its state and reason (not its observation, dropped on closing). Every call that takes `now_ns`
// first applies the time: lapsed claims go back, requests past their deadline expire (their ids
// wait in TakeExpired()), and requests closed longer than kKeepClosed_ns ago are forgotten (a very
// late answer then hears "no request"). Every claim that ends without an answer waits in
// TakeUnansweredClaims(), for the record.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <core/status.h>
#include <operator_queue/policy.h>
#include <operator_queue/queue_view.h>
#include <operator_queue/request.h>

namespace gf::operator_queue {

struct QueueOptions {
  int64_t claim_timeout_ns = 60'000'000'000;
  Policy policy = Policy::kFifo;
  // Expected operator time for shortest-service before anyone has been served.
  double prior_service_s = 10.0;
};

class OperatorQueue {
 public:
  explicit OperatorQueue(QueueOptions options = {}) : options_(options) {}

  // Adds a pending request; a request id seen before is refused.
  core::Status Add(Request request);

  // Takes effect for every later view; the requests keep their states.
  void SetPolicy(Policy policy) { options_.policy = policy; }
  Policy policy() const { return options_.policy; }

  // Open requests (pending, shown and claimed) in the policy's order.
  std::vector<Request> Open(int64_t now_ns);
  // Requests an operator can take (pending and shown), in the policy's order.
  std::vector<Request> Claimable(int64_t now_ns);
  std::optional<Request> Head(int64_t now_ns);
  // The counts and the bounded selection `query` asks for (queue_view.h).
  QueueView View(int64_t now_ns, const QueueQuery& query);

  // A pending request was drawn in an operator's view; true the first time.
  bool MarkShown(const std::string& request_id, int64_t now_ns);
  // `operator_id` takes the request: it must be claimable, or already claimed by the same operator
  // (which renews the claim).
  core::Result<Request> Claim(const std::string& request_id, const std::string& operator_id,
                              int64_t now_ns);
  // The claiming operator gives it back ("later"): offered again, after the requests not deferred.
  core::Status Defer(const std::string& request_id, const std::string& operator_id, int64_t now_ns);
  // The claiming operator gives it back as it is (called away to another): offered again in its
  // place in the policy's order, not put off. Refused as Defer is.
  core::Status GiveBack(const std::string& request_id, const std::string& operator_id,
                        int64_t now_ns);
  // The claiming operator answers: the request leaves the queue. Refused if it is not claimed by
  // that operator (someone else has it, it was answered, withdrawn, expired or is unknown).
  core::Result<Request> Answer(const std::string& request_id, const std::string& operator_id,
                               int64_t now_ns);
  // Withdraws an open request; false if it is unknown or no longer open.
  bool Withdraw(const std::string& request_id, const std::string& reason, int64_t now_ns);
  // `robot_id` now waits for its open look-aheads: they are served as ordinary requests. Returns
  // how many changed.
  int Needed(const std::string& robot_id);
  // Withdraws every open request of a robot; returns their ids.
  std::vector<std::string> WithdrawRobot(const std::string& robot_id, const std::string& reason,
                                         int64_t now_ns);
  // Ids of the requests that expired since the last call.
  std::vector<std::string> TakeExpired();
  // The claims that ended without an answer since the last call, in the order they ended.
  std::vector<UnansweredClaim> TakeUnansweredClaims();

  // Requests that ended (answered, withdrawn, expired) within `window_ns` before `now_ns`, the
  // latest first, at most `limit`: how a view learns why a request left it.
  std::vector<Request> RecentlyClosed(int64_t now_ns, int64_t window_ns, size_t limit = SIZE_MAX);

  // Known requests: open ones, and closed ones for `kKeepClosed_ns` after they ended.
  std::optional<Request> Find(const std::string& request_id) const;
  // Whether the request is open (pending, shown or claimed) as of the latest call that took a time,
  // as Find says, without copying it.
  bool IsOpen(const std::string& request_id) const { return open_.count(request_id) != 0; }
  size_t open() const;

  static constexpr int64_t kKeepClosed_ns = 600'000'000'000;

 private:
  void Advance(int64_t now_ns);
  // The open requests in the policy's order, after applying the time.
  std::vector<const Request*> OrderedOpen(int64_t now_ns);
  void Close(Request& r, RequestState state, std::string reason, int64_t now_ns);
  // Back to the queue, unclaimed (pending, or shown if it was ever drawn); a claim it had ends
  // unanswered at `now_ns`, for `why`.
  void Release(Request& r, int64_t now_ns, const char* why);
  // Notes r's claim as ended unanswered at now_ns, when r is claimed.
  void EndClaim(const Request& r, int64_t now_ns, const char* why);
  // Defer or GiveBack: the claiming operator (or anyone, for a claimable one) releases it.
  core::Status Unclaim(const std::string& request_id, const std::string& operator_id,
                       int64_t now_ns, bool put_off);
  core::Status Refusal(const Request& r) const;
  PolicyContext Context(int64_t now_ns) const;

  QueueOptions options_;
  std::map<std::string, Request> requests_;
  // Indexes into requests_, so that no call walks the closed requests kept for kKeepClosed_ns (at a
  // thousand robots, tens of thousands): the open ones (pointing into requests_, whose nodes stay
  // put), and the closed ones by when they ended.
  std::map<std::string, Request*> open_;
  std::multimap<int64_t, std::string> closed_by_end_;
  std::vector<std::string> expired_;
  std::vector<UnansweredClaim> unanswered_claims_;
  uint64_t arrivals_ = 0;  // requests ever added
  // Claim-to-answer times (s), per robot, the last few; their mean per robot, and their sum and
  // count over all robots (what shortest-service expects of a robot not served yet).
  std::map<std::string, std::deque<double>> service_s_;
  std::map<std::string, double> expected_service_s_;
  double remembered_service_s_ = 0.0;
  size_t remembered_service_ = 0;
  std::string last_served_robot_;
};

}  // namespace gf::operator_queue

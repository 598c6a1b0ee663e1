#include <orchestrator/request_router.h>

namespace gf::orchestrator {

using operator_queue::Request;

core::Status RequestRouter::Add(const Request& r) {
  if (core::Status s = queue_.Add(r); !s.ok()) return s;
  log_.RequestCreated(
      {r.request_id, r.job_id, r.robot_id, r.time_left_s, int64_t{r.actions_so_far}, r.created_ns});
  return core::Status::Ok();
}

void RequestRouter::RecordExpired(int64_t now_ns) {
  for (const std::string& id : queue_.TakeExpired()) {
    log_.RequestWithdrawn(id, "expired: the robot's time ran out", now_ns);
  }
  for (const operator_queue::UnansweredClaim& c : queue_.TakeUnansweredClaims()) {
    log_.ClaimUnanswered({c.request_id, c.operator_id, c.claimed_ns, c.released_ns, c.why});
  }
}

std::optional<Request> RequestRouter::Head(int64_t now_ns) {
  std::optional<Request> head = queue_.Head(now_ns);
  RecordExpired(now_ns);
  if (head) log_.RequestShown(head->request_id, now_ns);
  return head;
}

operator_queue::QueueView RequestRouter::View(int64_t now_ns,
                                              const operator_queue::QueueQuery& query) {
  operator_queue::QueueView view = queue_.View(now_ns, query);
  RecordExpired(now_ns);
  return view;
}

std::optional<Request> RequestRouter::Find(const std::string& request_id) const {
  return queue_.Find(request_id);
}

void RequestRouter::MarkDrawn(const std::string& request_id, int64_t now_ns) {
  queue_.MarkShown(request_id, now_ns);
  RecordExpired(now_ns);
  log_.RequestDrawn(request_id, now_ns);
}

core::Status RequestRouter::Claim(const std::string& request_id, const std::string& operator_id,
                                  int64_t now_ns) {
  auto claimed = queue_.Claim(request_id, operator_id, now_ns);
  RecordExpired(now_ns);
  if (!claimed.ok()) return claimed.status();
  log_.RequestClaimed(request_id, operator_id, now_ns);
  return core::Status::Ok();
}

core::Status RequestRouter::Defer(const std::string& request_id, const std::string& operator_id,
                                  int64_t now_ns) {
  core::Status s = queue_.Defer(request_id, operator_id, now_ns);
  RecordExpired(now_ns);
  return s;
}

core::Status RequestRouter::GiveBack(const std::string& request_id, const std::string& operator_id,
                                     int64_t now_ns) {
  core::Status s = queue_.GiveBack(request_id, operator_id, now_ns);
  RecordExpired(now_ns);
  return s;
}

core::Result<Request> RequestRouter::Answer(const std::string& request_id,
                                            const std::string& operator_id,
                                            const std::string& answer_json, int64_t now_ns) {
  const std::optional<Request> before = queue_.Find(request_id);
  if (!before) return core::Status::Error("no request " + request_id);
  const bool held =
      before->state == operator_queue::RequestState::kClaimed && before->operator_id == operator_id;
  if (queue_.Claim(request_id, operator_id, now_ns).ok() && !held) {
    log_.RequestClaimed(request_id, operator_id, now_ns);
  }
  auto answered = queue_.Answer(request_id, operator_id, now_ns);
  RecordExpired(now_ns);
  if (!answered.ok()) return answered.status();
  log_.RequestAnswered(request_id, answer_json, now_ns);
  return answered;
}

bool RequestRouter::Withdraw(const std::string& request_id, const std::string& reason,
                             int64_t now_ns) {
  const bool withdrawn = queue_.Withdraw(request_id, reason, now_ns);
  RecordExpired(now_ns);
  if (withdrawn) log_.RequestWithdrawn(request_id, reason, now_ns);
  return withdrawn;
}

size_t RequestRouter::WithdrawRobot(const std::string& robot_id, const std::string& reason,
                                    int64_t now_ns) {
  const std::vector<std::string> withdrawn = queue_.WithdrawRobot(robot_id, reason, now_ns);
  RecordExpired(now_ns);
  for (const std::string& id : withdrawn) log_.RequestWithdrawn(id, reason, now_ns);
  return withdrawn.size();
}

}  // namespace gf::orchestrator

// RecordingFleetLog: an analytics::FleetLog that keeps what it is told in memory, for tests of the
// fleet's logic that check what was recorded without a database. Thread-safe.
#pragma once

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include <analytics/fleet_log.h>

namespace gf::testing {

class RecordingFleetLog final : public analytics::FleetLog {
 public:
  // Why `request_id` was withdrawn (the last reason recorded), or "(none)".
  std::string Withdrawal(const std::string& request_id) const {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = withdrawn_.find(request_id);
    return it == withdrawn_.end() ? "(none)" : it->second;
  }
  // The answers recorded, by request id.
  std::map<std::string, std::string> answers() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return answers_;
  }
  std::vector<analytics::RequestCreatedRecord> created() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return created_;
  }
  std::vector<analytics::EventRecord> events() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return events_;
  }
  std::vector<analytics::RobotStateRecord> states() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return states_;
  }

  void WorkerJoined(const analytics::WorkerJoinedRecord&) override {}
  void WorkerClockOffset(const std::string&, double) override {}
  void WorkerLeft(const std::string&, int64_t) override {}
  void RobotStateEntered(const analytics::RobotStateRecord& r) override {
    std::lock_guard<std::mutex> lock(mutex_);
    states_.push_back(r);
  }
  void RequestCreated(const analytics::RequestCreatedRecord& r) override {
    std::lock_guard<std::mutex> lock(mutex_);
    created_.push_back(r);
  }
  void RequestShown(const std::string&, int64_t) override {}
  void RequestDrawn(const std::string&, int64_t) override {}
  void RequestClaimed(const std::string&, const std::string&, int64_t) override {}
  void RequestAnswered(const std::string& id, const std::string& answer_json, int64_t) override {
    std::lock_guard<std::mutex> lock(mutex_);
    answers_[id] = answer_json;
  }
  void RequestDelivered(const std::string&, int64_t) override {}
  void RequestWithdrawn(const std::string& id, const std::string& reason, int64_t) override {
    std::lock_guard<std::mutex> lock(mutex_);
    withdrawn_[id] = reason;
  }
  void ClaimUnanswered(const analytics::UnansweredClaimRecord& r) override {
    std::lock_guard<std::mutex> lock(mutex_);
    unanswered_claims_.push_back(r);
  }
  std::vector<analytics::UnansweredClaimRecord> unanswered_claims() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return unanswered_claims_;
  }
  void Action(const analytics::ActionRecord& r) override {
    std::lock_guard<std::mutex> lock(mutex_);
    actions_.push_back(r);
  }
  std::vector<analytics::ActionRecord> actions() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return actions_;
  }
  void Event(const analytics::EventRecord& r) override {
    std::lock_guard<std::mutex> lock(mutex_);
    events_.push_back(r);
  }

 private:
  mutable std::mutex mutex_;
  std::vector<analytics::ActionRecord> actions_;
  std::map<std::string, std::string> withdrawn_;
  std::vector<analytics::UnansweredClaimRecord> unanswered_claims_;
  std::map<std::string, std::string> answers_;
  std::vector<analytics::RequestCreatedRecord> created_;
  std::vector<analytics::EventRecord> events_;
  std::vector<analytics::RobotStateRecord> states_;
};

}  // namespace gf::testing

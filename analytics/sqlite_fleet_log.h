// SqliteFleetLog: the FleetLog (analytics/fleet_log.h) written to the fleet's database through a
// Recorder, so that no call waits for SQLite. The recorder must outlive it.
#pragma once

#include <analytics/fleet_log.h>
#include <analytics/recorder.h>

namespace gf::analytics {

class SqliteFleetLog final : public FleetLog {
 public:
  explicit SqliteFleetLog(Recorder& recorder) : recorder_(recorder) {}

  void WorkerJoined(const WorkerJoinedRecord& r) override;
  void WorkerClockOffset(const std::string& robot_id, double clock_offset_s) override;
  void WorkerLeft(const std::string& robot_id, int64_t at_ns) override;
  void RobotStateEntered(const RobotStateRecord& r) override;
  void RequestCreated(const RequestCreatedRecord& r) override;
  void RequestShown(const std::string& request_id, int64_t at_ns) override;
  void RequestDrawn(const std::string& request_id, int64_t at_ns) override;
  void RequestClaimed(const std::string& request_id, const std::string& operator_id,
                      int64_t at_ns) override;
  void RequestAnswered(const std::string& request_id, const std::string& answer_json,
                       int64_t at_ns) override;
  void RequestDelivered(const std::string& request_id, int64_t at_ns) override;
  void RequestWithdrawn(const std::string& request_id, const std::string& reason,
                        int64_t at_ns) override;
  void ClaimUnanswered(const UnansweredClaimRecord& r) override;
  void Action(const ActionRecord& r) override;
  void Event(const EventRecord& r) override;

 private:
  Recorder& recorder_;
};

}  // namespace gf::analytics

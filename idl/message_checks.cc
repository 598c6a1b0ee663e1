#include <cmath>
#include <initializer_list>

#include <idl/message_checks.h>

namespace gf::idl {
namespace {

bool Finite(std::initializer_list<double> values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

bool IdOk(const std::string& id) { return !id.empty() && id.size() <= kMaxIdLength; }

bool HeaderOk(const MessageHeader& h) { return IdOk(h.robot_id) && h.seq != 0; }

}  // namespace

bool WellFormed(const WorkerAnnouncement& m) { return HeaderOk(m.header); }

bool WellFormed(const JobAssignment& m) {
  return HeaderOk(m.header) && IdOk(m.job_id) && Finite({m.time_limit_s, m.push_time_limit_s}) &&
         m.time_limit_s > 0.0 && m.push_time_limit_s > 0.0;
}

bool WellFormed(const JobCancel& m) { return HeaderOk(m.header) && IdOk(m.job_id); }

bool WellFormed(const RobotStatus& m) {
  return HeaderOk(m.header) && Finite({m.used_s, m.budget_s});
}

bool WellFormed(const GuidanceRequest& m) {
  return HeaderOk(m.header) && IdOk(m.request_id) && Finite({m.time_left_s});
}

bool WellFormed(const GuidanceAnswer& m) {
  return HeaderOk(m.header) && IdOk(m.request_id) && Finite({m.x, m.y}) &&
         (m.reach || !m.object.empty());
}

bool WellFormed(const RequestWithdrawal& m) { return HeaderOk(m.header) && IdOk(m.request_id); }

bool WellFormed(const ActionReport& m) { return HeaderOk(m.header) && IdOk(m.job_id); }

bool WellFormed(const JobResult& m) {
  return HeaderOk(m.header) && IdOk(m.job_id) && !m.result_json.empty();
}

bool WellFormed(const PoseSample& m) {
  if (!HeaderOk(m.header) || !Finite({m.robot_x, m.robot_y, m.robot_yaw}) ||
      m.objects_xy.size() % 2 != 0) {
    return false;
  }
  for (double v : m.objects_xy) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace gf::idl

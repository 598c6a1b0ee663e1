// Who writes what on the fleet's wire, and where: the orchestrator writes jobs, cancellations and
// answers; a robot writes everything else about itself. Each writer is in one DDS partition that
// says whom it speaks for - "fleet" for the orchestrator, "robots/ID" for robot ID - and readers
// read the partitions of the side that writes the topic ("fleet", or "robots/*").
//
// The partitions are what binds a robot id to a participant. A receiver hands on a sample about
// robot ID only when the writer that sent it is in partition "robots/ID" (idl/dds_bus.cc). Without
// DDS Security this catches a mis-wired participant and nothing more, since anyone may create a
// writer in any partition. With it, each participant's signed permissions name the partitions it
// may write in (robot rN: "robots/rN" only; security init, docs/security.md), and a participant
// whose writer is in a partition its permissions do not grant is never matched.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <idl/bus.h>

namespace gf::idl {

enum class WireRole { kOrchestrator, kRobot };

inline constexpr std::array<Topic, 10> kAllTopics = {
    Topic::kWorkerAnnouncement, Topic::kJobAssignment,   Topic::kJobCancel,
    Topic::kRobotStatus,        Topic::kGuidanceRequest, Topic::kGuidanceAnswer,
    Topic::kRequestWithdrawal,  Topic::kActionReport,    Topic::kJobResult,
    Topic::kPoseSample};

// The DDS topic name (a null-terminated literal).
constexpr std::string_view TopicName(Topic topic) {
  switch (topic) {
    case Topic::kWorkerAnnouncement:
      return "gf_worker_announcement";
    case Topic::kJobAssignment:
      return "gf_job_assignment";
    case Topic::kJobCancel:
      return "gf_job_cancel";
    case Topic::kRobotStatus:
      return "gf_robot_status";
    case Topic::kGuidanceRequest:
      return "gf_guidance_request";
    case Topic::kGuidanceAnswer:
      return "gf_guidance_answer";
    case Topic::kRequestWithdrawal:
      return "gf_request_withdrawal";
    case Topic::kActionReport:
      return "gf_action_report";
    case Topic::kJobResult:
      return "gf_job_result";
    case Topic::kPoseSample:
      return "gf_pose_sample";
  }
  return "gf_unknown";
}

// The role whose participants write `topic`; the other role reads it.
constexpr WireRole WriterOf(Topic topic) {
  return topic == Topic::kJobAssignment || topic == Topic::kJobCancel ||
                 topic == Topic::kGuidanceAnswer
             ? WireRole::kOrchestrator
             : WireRole::kRobot;
}

inline constexpr std::string_view kOrchestratorPartition = "fleet";
inline constexpr std::string_view kEveryRobotPartition = "robots/*";
// "robots/" + robot_id: where robot `robot_id`'s writers are.
std::string RobotPartition(std::string_view robot_id);

// The one partition of the writers of `role` named `sender`, and the partition pattern of the
// readers of topics that `role` writes.
std::string WriterPartition(WireRole role, std::string_view sender);
std::string_view ReaderPartition(WireRole writer);

// What a participant of `role` named `sender` writes and reads, where: the content of its DDS
// Security permissions (security init).
struct WireAccess {
  std::vector<std::string> publish_topics;
  std::string publish_partition;
  std::vector<std::string> subscribe_topics;
  std::string subscribe_partition;
};
WireAccess AccessOf(WireRole role, std::string_view sender);

}  // namespace gf::idl

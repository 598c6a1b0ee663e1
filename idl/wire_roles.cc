#include <idl/wire_roles.h>

namespace gf::idl {

std::string RobotPartition(std::string_view robot_id) { return "robots/" + std::string(robot_id); }

std::string WriterPartition(WireRole role, std::string_view sender) {
  return role == WireRole::kOrchestrator ? std::string(kOrchestratorPartition)
                                         : RobotPartition(sender);
}

std::string_view ReaderPartition(WireRole writer) {
  return writer == WireRole::kOrchestrator ? kOrchestratorPartition : kEveryRobotPartition;
}

WireAccess AccessOf(WireRole role, std::string_view sender) {
  const WireRole other =
      role == WireRole::kOrchestrator ? WireRole::kRobot : WireRole::kOrchestrator;
  WireAccess access;
  access.publish_partition = WriterPartition(role, sender);
  access.subscribe_partition = std::string(ReaderPartition(other));
  for (const Topic t : kAllTopics) {
    (WriterOf(t) == role ? access.publish_topics : access.subscribe_topics)
        .emplace_back(TopicName(t));
  }
  return access;
}

}  // namespace gf::idl

#include <string>

#include <core/plain_text.h>
#include <terminal/page_view.h>

namespace gf::terminal {
namespace {

constexpr size_t kMaxFilterChars = 64;
constexpr size_t kMaxFirst = 1'000'000;

core::Result<size_t> Count(const nlohmann::json& message, const char* field, size_t fallback,
                           size_t most) {
  if (!message.contains(field)) return fallback;
  const nlohmann::json& v = message[field];
  if (!v.is_number_integer() || v.get<int64_t>() < 0 ||
      static_cast<uint64_t>(v.get<int64_t>()) > most) {
    return core::Status::Error(std::string(field) + " must be a whole number from 0 to " +
                               std::to_string(most));
  }
  return static_cast<size_t>(v.get<int64_t>());
}

}  // namespace

bool IsViewMessage(const nlohmann::json& message) {
  return message.is_object() && message.contains("op") && message["op"] == "view";
}

core::Result<orchestrator::RobotQuery> ParseRobotQuery(const nlohmann::json& message) {
  orchestrator::RobotQuery q;
  if (!message.is_object()) return core::Status::Error("a view is a JSON object");
  if (message.contains("show")) {
    const auto show = message["show"].is_string()
                          ? orchestrator::kRobotShowNames.Parse(message["show"].get<std::string>())
                          : std::nullopt;
    if (!show) return core::Status::Error("show must be one of all, waiting, faulted, lost");
    q.show = *show;
  }
  if (message.contains("robot")) {
    if (!message["robot"].is_string())
      return core::Status::Error("robot must be a piece of a robot id");
    const std::string robot = message["robot"].get<std::string>();
    if (robot.size() > kMaxFilterChars)
      return core::Status::Error("robot is at most 64 characters");
    if (!robot.empty() && !core::IsPlainName(robot, kMaxFilterChars, /*slash=*/true))
      return core::Status::Error("robot may hold letters, digits and - _ . / only");
    q.id_contains = robot;
  }
  auto first = Count(message, "first", q.first, kMaxFirst);
  if (!first.ok()) return first.status();
  auto count = Count(message, "count", q.count, kMaxTiles);
  if (!count.ok()) return count.status();
  q.first = *first;
  q.count = *count;
  return q;
}

}  // namespace gf::terminal

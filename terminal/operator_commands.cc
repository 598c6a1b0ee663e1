#include <algorithm>

#include <core/plain_text.h>
#include <orchestrator/answer_check.h>
#include <terminal/operator_commands.h>

namespace gf::terminal {
namespace {

using nlohmann::json;

core::Status RequireString(const json& command, const char* field, std::string& out) {
  if (!command.contains(field) || !command[field].is_string() ||
      command[field].get<std::string>().empty()) {
    return core::Status::Error(std::string("\"") + field + "\" must be a non-empty string");
  }
  out = command[field].get<std::string>();
  return core::Status::Ok();
}

core::Status ParseAnswer(const json& command, orchestrator::OperatorAnswer& answer) {
  if (command.contains("reach") && !command["reach"].is_boolean())
    return core::Status::Error("\"reach\" must be true or false");
  answer.reach = command.value("reach", false);
  if (command.contains("basis")) {
    if (!command["basis"].is_string()) return core::Status::Error("\"basis\" must be a string");
    answer.basis = command["basis"].get<std::string>();
    if (core::Status s = orchestrator::CheckBasis(answer); !s.ok()) return s;
  }
  if (answer.reach) return core::Status::Ok();
  if (core::Status s = RequireString(command, "object", answer.object); !s.ok()) {
    return core::Status::Error("a push needs \"object\" (a name) and \"x\", \"y\" (metres); " +
                               s.message());
  }
  for (const char* axis : {"x", "y"}) {
    if (!command.contains(axis) || !command[axis].is_number())
      return core::Status::Error(std::string("\"") + axis + "\" must be a number (metres)");
  }
  answer.x = command["x"].get<double>();
  answer.y = command["y"].get<double>();
  return core::Status::Ok();
}

core::Status Execute(orchestrator::OperatorClient& client, const std::string& operator_id,
                     const std::string& op, const json& command, json& reply) {
  if (op == "policy") {
    std::string name;
    if (core::Status s = RequireString(command, "name", name); !s.ok()) return s;
    return client.SetPolicy(name);
  }
  if (op == "drawn") {
    if (!command.contains("request_ids") || !command["request_ids"].is_array())
      return core::Status::Error("\"request_ids\" must be an array of request ids");
    for (const json& id : command["request_ids"]) {
      if (id.is_string()) client.MarkDrawn(id.get<std::string>(), operator_id);
    }
    return core::Status::Ok();
  }
  std::string id;
  if (core::Status s = RequireString(command, "request_id", id); !s.ok()) return s;
  reply["request_id"] = id;
  if (op == "claim") return client.Claim(id, operator_id);
  if (op == "later") return client.Defer(id, operator_id);
  if (op == "answer") {
    orchestrator::OperatorAnswer answer;
    if (core::Status s = ParseAnswer(command, answer); !s.ok()) return s;
    return client.Answer(id, operator_id, answer);
  }
  return core::Status::Error("unknown command \"" + op +
                             "\"; expected claim, answer, later, drawn or policy");
}

}  // namespace

json RunCommand(orchestrator::OperatorClient& client, const std::string& operator_id,
                const std::string& text, bool watch_only) {
  json reply = {{"type", "result"}, {"ok", false}};
  if (text.size() > kMaxCommandBytes) {
    reply["error"] = "a command is at most " + std::to_string(kMaxCommandBytes) + " bytes";
    return reply;
  }
  if (core::JsonNestingDepth(text, kMaxCommandDepth) > kMaxCommandDepth) {
    reply["error"] = "a command nests at most " + std::to_string(kMaxCommandDepth) + " levels";
    return reply;
  }
  const json command = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (command.is_discarded() || !command.is_object()) {
    reply["error"] = "a command must be a JSON object";
    return reply;
  }
  if (command.contains("seq")) {
    const json& seq = command["seq"];
    if (seq.is_number() || (seq.is_string() && seq.get<std::string>().size() <= 64)) {
      reply["seq"] = seq;
    }
  }
  if (!command.contains("op") || !command["op"].is_string()) {
    reply["error"] = "a command needs \"op\"";
    return reply;
  }
  const std::string op = command["op"].get<std::string>();
  reply["op"] = op;
  if (watch_only && op != "drawn") {
    reply["error"] =
        "this page only watches: its access token does not answer (the synthetic operator does, "
        "or it was opened with ?watch=1)";
    return reply;
  }
  try {
    const core::Status s = Execute(client, operator_id, op, command, reply);
    reply["ok"] = s.ok();
    if (!s.ok()) reply["error"] = s.message();
  } catch (const json::exception& e) {  // a value of an unexpected type
    reply["error"] = std::string("malformed command: ") + e.what();
  }
  return reply;
}

}  // namespace gf::terminal

// guidefleet queue | answer: the text client of the operator terminal, for scripts and SSH
// sessions. Both talk to the orchestrator's terminal server over HTTP (terminal/http_client.h),
// with the same command protocol as the web page (terminal/operator_commands.h).
#include <chrono>
#include <cmath>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <cli/commands.h>
#include <cli/stop_signal.h>
#include <core/plain_text.h>
#include <terminal/http_client.h>
#include <terminal/token_file.h>

namespace gf::cli {
namespace {

// Where the terminal is, and the access token to present: --token, or the one the orchestrator
// left in its token file for --operator (or its first operator).
struct Endpoint {
  std::string host = "127.0.0.1";
  uint16_t port = 8080;
  std::string token;
  std::string token_file;  // empty: terminal::DefaultTokenFile(port)
  std::string operator_id;
  std::string tls_ca;  // https, verified against this authority
  void Register(CLI::App& app) {
    app.add_option("--host", host, "Where the orchestrator's terminal listens")
        ->capture_default_str();
    app.add_option("--port", port, "Its port")->capture_default_str();
    app.add_option("--token", token,
                   "The terminal's access token (default: from the token file the orchestrator "
                   "left)");
    app.add_option("--token-file", token_file,
                   "The orchestrator's token file (default $XDG_RUNTIME_DIR/guidefleet/"
                   "terminal-PORT.json)");
    app.add_option("--operator", operator_id,
                   "Whose token to use from the token file (default: its first operator)");
    app.add_option("--tls-ca", tls_ca,
                   "Speak https, trusting this authority's certificates (lab-ca.pem of "
                   "`guidefleet security tls`)")
        ->check(CLI::ExistingFile);
  }
  // The token to present; fails with the reason when there is none.
  core::Result<std::string> Token() const {
    if (!token.empty()) return token;
    return terminal::ReadTokenFile(
        token_file.empty() ? terminal::DefaultTokenFile(port) : token_file, operator_id);
  }
  core::Result<terminal::HttpReply> Call(const std::string& method, const std::string& target,
                                         const std::string& body = "") const {
    auto t = Token();
    if (!t.ok()) return t.status();
    auto reply = terminal::HttpCall(host, port, method, target, body, 10.0,
                                    terminal::BearerToken(*t), {!tls_ca.empty(), tls_ca});
    if (!reply.ok() && tls_ca.empty()) {
      return core::Status::Error(reply.message() +
                                 " (if the terminal speaks https, give --tls-ca FILE)");
    }
    return reply;
  }
};

// The terminal's snapshot: the queue's counts and its first requests (at most 500; and the one
// `request_id` names, wherever it is queued).
core::Result<nlohmann::json> FetchSnapshot(const Endpoint& at, const std::string& request_id = "") {
  auto reply = at.Call(
      "GET",
      "/api/snapshot?head=500" +
          (request_id.empty() ? std::string() : "&request=" + core::PercentEncoded(request_id)));
  if (!reply.ok()) return reply.status();
  if (reply->status == 400) {
    return core::Status::Error(
        fmt::format("{}:{} refused the query (HTTP 400): {}", at.host, at.port, reply->body));
  }
  if (reply->status == 401 || reply->status == 403) {
    return core::Status::Error(fmt::format("{}:{} refused us (HTTP {}): {}", at.host, at.port,
                                           reply->status, reply->body));
  }
  nlohmann::json doc = nlohmann::json::parse(reply->body, nullptr, false);
  if (reply->status != 200 || !doc.is_object() || !doc.contains("requests")) {
    return core::Status::Error(fmt::format("{}:{} is not a guidefleet terminal (HTTP {})", at.host,
                                           at.port, reply->status));
  }
  return doc;
}

// A request's suggested action, as the observation carries it; null when it has none.
nlohmann::json SuggestionOf(const nlohmann::json& request) {
  if (!request.contains("observation") || !request["observation"].is_object()) return nullptr;
  const nlohmann::json& obs = request["observation"];
  if (!obs.contains("suggestion") || !obs["suggestion"].is_object()) return nullptr;
  return obs["suggestion"];
}

// "reach", "push o4 -> (1.550, 0.120)", or "-".
std::string SuggestionText(const nlohmann::json& request) {
  const nlohmann::json s = SuggestionOf(request);
  if (!s.is_object()) return "-";
  if (s.value("action", "") == "reach") return "reach";
  return fmt::format("push {} -> ({:.3f}, {:.3f})", s.value("object", "?"), s.value("x", 0.0),
                     s.value("y", 0.0));
}

void PrintTable(const nlohmann::json& snapshot) {
  const auto& requests = snapshot["requests"];
  const size_t open = snapshot.contains("queue") ? snapshot["queue"].value("open", requests.size())
                                                 : requests.size();
  fmt::print("{} open requests{}, queue order {}\n", open,
             open > requests.size() ? fmt::format(" (the first {} listed)", requests.size()) : "",
             snapshot.value("policy", std::string("?")));
  if (requests.empty()) return;
  fmt::print("{:<24} {:<10} {:<22} {:>9} {:>9} {:>8}  {:<16} {}\n", "REQUEST", "ROBOT", "STATE",
             "WAITING", "LEFT", "ACTIONS", "LAST OUTCOME", "SUGGESTION");
  for (const auto& r : requests) {
    std::string st = r.value("state", "");
    if (st == "claimed") st += " by " + r.value("operator", "");
    if (r.value("deferred", false)) st += " (later)";
    fmt::print("{:<24} {:<10} {:<22} {:>7.1f} s {:>7.0f} s {:>8}  {:<16} {}\n",
               r.value("request_id", ""), r.value("robot_id", ""), st, r.value("waiting_s", 0.0),
               r.value("time_left_s", 0.0), r.value("actions_so_far", 0),
               r.value("last_outcome", ""), SuggestionText(r));
  }
}

struct QueueArgs {
  Endpoint at;
  bool watch = false;
  bool json = false;
  double interval_s = 1.0;
};

int RunQueue(const QueueArgs& args) {
  CatchStopSignals();
  const bool tty = isatty(STDOUT_FILENO) != 0;
  do {
    auto snapshot = FetchSnapshot(args.at);
    if (!snapshot.ok()) {
      fmt::print(stderr, "guidefleet queue: {}\n", snapshot.message());
      return 1;
    }
    if (args.json) {
      // One document per refresh, on one line: a stream a script can read line by line.
      fmt::print("{}\n", (*snapshot)["requests"].dump(args.watch ? -1 : 2));
    } else {
      if (args.watch && tty) fmt::print("\x1b[H\x1b[2J");
      PrintTable(*snapshot);
    }
    std::fflush(stdout);
    for (double waited = 0.0; args.watch && !StopFlag() && waited < args.interval_s;
         waited += 0.05) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  } while (args.watch && !StopFlag());
  return 0;
}

struct AnswerArgs {
  Endpoint at;
  std::string request_id;
  bool accept = false;  // send the request's suggestion
  bool reach = false;
  std::string object;
  std::string target;
};

// Whether `command` (an answer) is the suggestion, an edit of it, or another action.
std::string Basis(const nlohmann::json& suggestion, const nlohmann::json& command) {
  const bool reach = command.value("reach", false);
  if (suggestion.value("action", "") == "reach") return reach ? "suggestion" : "own";
  if (reach || suggestion.value("object", "") != command.value("object", "")) return "own";
  const double dx = suggestion.value("x", 0.0) - command.value("x", 0.0);
  const double dy = suggestion.value("y", 0.0) - command.value("y", 0.0);
  return std::hypot(dx, dy) < 1e-9 ? "suggestion" : "changed";
}

int RunAnswer(const AnswerArgs& args) {
  nlohmann::json command = {{"op", "answer"}, {"request_id", args.request_id}};
  // The request's suggestion, to send (--accept) or to say how this answer relates to it.
  nlohmann::json suggestion = nullptr;
  if (auto snapshot = FetchSnapshot(args.at, args.request_id); snapshot.ok()) {
    for (const auto& r : (*snapshot)["requests"]) {
      if (r.value("request_id", "") == args.request_id) suggestion = SuggestionOf(r);
    }
  } else if (args.accept) {
    fmt::print(stderr, "guidefleet answer: {}\n", snapshot.message());
    return 1;
  }
  if (args.accept) {
    if (!suggestion.is_object()) {
      fmt::print(stderr, "guidefleet answer: request {} is not open or carries no suggestion\n",
                 args.request_id);
      return 1;
    }
    if (suggestion.value("action", "") == "reach") {
      command["reach"] = true;
    } else {
      command["object"] = suggestion.value("object", "");
      command["x"] = suggestion.value("x", 0.0);
      command["y"] = suggestion.value("y", 0.0);
    }
  } else if (args.reach) {
    command["reach"] = true;
  } else {
    double x = 0.0, y = 0.0;
    char tail = 0;
    if (std::sscanf(args.target.c_str(), "%lf,%lf%c", &x, &y, &tail) != 2) {
      fmt::print(stderr, "guidefleet answer: --target must be X,Y in metres (got '{}')\n",
                 args.target);
      return 2;
    }
    command["object"] = args.object;
    command["x"] = x;
    command["y"] = y;
  }
  if (suggestion.is_object()) command["basis"] = Basis(suggestion, command);
  auto reply = args.at.Call("POST", "/api/command", command.dump());
  if (!reply.ok()) {
    fmt::print(stderr, "guidefleet answer: {}\n", reply.message());
    return 1;
  }
  const nlohmann::json result = nlohmann::json::parse(reply->body, nullptr, false);
  if (!result.is_object()) {
    fmt::print(stderr, "guidefleet answer: unexpected reply (HTTP {}): {}\n", reply->status,
               reply->body);
    return 1;
  }
  if (!result.value("ok", false)) {
    fmt::print(stderr, "guidefleet answer: refused: {}\n", result.value("error", "no reason"));
    return 1;
  }
  fmt::print("answered {}: {}{}\n", args.request_id,
             command.value("reach", false)
                 ? std::string("reach the goal")
                 : fmt::format("push {} to ({}, {})", command.value("object", ""),
                               command["x"].get<double>(), command["y"].get<double>()),
             command.contains("basis") ? " [" + command["basis"].get<std::string>() + "]" : "");
  return 0;
}

}  // namespace

void RegisterQueueCommands(CLI::App& root, int& exit_code) {
  auto queue_args = std::make_shared<QueueArgs>();
  CLI::App* queue =
      root.add_subcommand("queue", "List the requests waiting for an operator (text terminal)");
  queue_args->at.Register(*queue);
  queue->add_flag("--watch", queue_args->watch, "Refresh until Ctrl-C");
  queue->add_flag("--json", queue_args->json, "Print the requests as JSON (docs/terminal.md)");
  queue->add_option("--interval", queue_args->interval_s, "Seconds between refreshes with --watch")
      ->check(CLI::Range(0.05, 3600.0))
      ->capture_default_str();
  queue->callback([queue_args, &exit_code] { exit_code = RunQueue(*queue_args); });

  auto answer_args = std::make_shared<AnswerArgs>();
  CLI::App* answer = root.add_subcommand(
      "answer", "Answer one request: reach the goal, or push an object to a target point");
  answer->add_option("request_id", answer_args->request_id, "The request (see `guidefleet queue`)")
      ->required();
  auto* accept = answer->add_flag("--accept", answer_args->accept,
                                  "Send the request's suggested action (see `guidefleet queue`)");
  auto* reach = answer->add_flag("--reach", answer_args->reach, "Reach for the goal now");
  auto* object = answer->add_option("--object", answer_args->object, "The object to push, by name");
  auto* target = answer->add_option("--target", answer_args->target,
                                    "Centre of the target region, X,Y in metres");
  object->needs(target);
  target->needs(object);
  reach->excludes(object);
  reach->excludes(target);
  accept->excludes(reach);
  accept->excludes(object);
  accept->excludes(target);
  answer_args->at.Register(*answer);
  answer->callback([answer_args, &exit_code] {
    if (!answer_args->accept && !answer_args->reach && answer_args->object.empty()) {
      throw CLI::ValidationError("answer", "give --accept, --reach, or --object NAME --target X,Y");
    }
    exit_code = RunAnswer(*answer_args);
  });
}

}  // namespace gf::cli

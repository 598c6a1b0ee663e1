#include <algorithm>
#include <chrono>
#include <exception>
#include <optional>
#include <string>
#include <thread>

#include <spdlog/spdlog.h>

#include <core/catch_all.h>
#include <core/clock.h>
#include <orchestrator/automatic_operator.h>

namespace gf::orchestrator {

AutomaticOperator::AutomaticOperator(OperatorClient& client, std::string operator_id,
                                     DecideFn decide, double switching_cost_s)
    : client_(client),
      id_(std::move(operator_id)),
      decide_(std::move(decide)),
      switching_cost_s_(switching_cost_s) {
  thread_ = std::thread([this] { Loop(); });
}

AutomaticOperator::~AutomaticOperator() {
  stop_ = true;
  thread_.join();
}

bool AutomaticOperator::ARobotWaitsElsewhere(const std::string& ahead_id) {
  operator_queue::QueueQuery query;
  query.head = 1;
  query.claimed = 0;
  query.closed = 0;
  query.include = ahead_id;
  const operator_queue::QueueView view = client_.Queue(query);
  bool waits_elsewhere = false;
  for (const operator_queue::Request& r : view.requests) {
    if (r.request_id == ahead_id) {
      if (!r.ahead) return false;  // its robot came to wait for it: finish it
    } else if (r.claimable() && !r.ahead && !r.deferred) {
      waits_elsewhere = true;
    }
  }
  return waits_elsewhere;
}

void AutomaticOperator::Loop() {
  std::string last_robot;
  while (!stop_) {
    // The thread's top level: a step that throws (a queue call out of memory, say) is logged, and
    // the operator goes on with the next request after a pause.
    if (const std::optional<std::string> broke = core::CatchAll([&] { ServeOne(last_robot); })) {
      spdlog::error("operator {}: serving a request failed, going on: {}", id_, *broke);
      // What it held goes back to the queue, in its place, rather than waiting for the claim to
      // lapse while its robot waits.
      if (!holding_.empty()) (void)core::CatchAll([&] { (void)client_.GiveBack(holding_, id_); });
      holding_.clear();
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
}

void AutomaticOperator::ServeOne(std::string& last_robot) {
  std::erase_if(interrupted_, [this](const auto& entry) { return !client_.IsOpen(entry.first); });
  const auto request = client_.NextRequest(id_, 0.2);
  if (!request) return;
  if (core::Status claimed = client_.Claim(request->request_id, id_); !claimed.ok()) return;
  holding_ = request->request_id;
  const double started = core::WallSeconds();
  double thought_before = 0.0;
  core::Result<AutomaticDecision> decision = core::Status::Error("no decision");
  if (auto resumed = interrupted_.find(request->request_id); resumed != interrupted_.end()) {
    decision = resumed->second.decision;
    thought_before = resumed->second.thought_s;
    interrupted_.erase(resumed);
  } else {
    // A decision that throws (on an observation from the wire, say) is
    // that request's failure, answered as one that cannot be decided; the operator goes on.
    try {
      decision = decide_(*request);
    } catch (const std::exception& e) {
      decision = core::Status::Error(std::string("the decision failed: ") + e.what());
    }
    if (!decision.ok()) {
      spdlog::error("operator {}: cannot decide on {}: {}; answering reach", id_,
                    request->request_id, decision.message());
      decision = AutomaticDecision{OperatorAnswer{true, "", 0.0, 0.0}, 0.0};
    }
  }
  double switching = 0.0;
  if (!last_robot.empty() && request->robot_id != last_robot) switching = switching_cost_s_;
  last_robot = request->robot_id;
  const double think = switching + std::max(0.0, decision->think_s - thought_before);
  // Think on the wall clock, but give up as soon as the request is withdrawn or we are stopped,
  // and give a look-ahead back when a robot waits for another request.
  bool gave_back = false;
  double next_look = started + kGiveWayPoll_s;
  while (!stop_ && core::WallSeconds() - started < think && client_.IsOpen(request->request_id)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (!request->ahead || core::WallSeconds() < next_look) continue;
    next_look = core::WallSeconds() + kGiveWayPoll_s;
    if (ARobotWaitsElsewhere(request->request_id) &&
        client_.GiveBack(request->request_id, id_).ok()) {
      gave_back = true;
      break;
    }
  }
  if (stop_) return;
  const double held = core::WallSeconds() - started;
  busy_ns_ += static_cast<int64_t>(held * 1e9);
  if (gave_back) {
    const double thought = thought_before + std::max(0.0, held - switching);
    interrupted_[request->request_id] = Interrupted{*decision, thought};
    ++given_back_;
    given_back_ns_ += static_cast<int64_t>(held * 1e9);
    holding_.clear();
    spdlog::debug("operator {}: gave look-ahead {} back after {:.1f} s for a robot that waits", id_,
                  request->request_id, held);
    return;
  }
  const core::Status answered = client_.Answer(request->request_id, id_, decision->answer);
  holding_.clear();
  if (!answered.ok()) {
    spdlog::info("operator {}: {}", id_, answered.message());
  } else {
    ++answered_;
  }
}

}  // namespace gf::orchestrator

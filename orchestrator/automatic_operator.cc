#include <chrono>
#include <exception>
#include <string>

#include <spdlog/spdlog.h>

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

void AutomaticOperator::Loop() {
  std::string last_robot;
  while (!stop_) {
    const auto request = client_.NextRequest(id_, 0.2);
    if (!request) continue;
    if (core::Status claimed = client_.Claim(request->request_id, id_); !claimed.ok()) continue;
    const double started = core::WallSeconds();
    // The thread's top level: a decision that throws (on an observation from the wire, say) is
    // that request's failure, answered as one that cannot be decided; the operator goes on.
    core::Result<AutomaticDecision> decision = core::Status::Error("no decision");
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
    double think = decision->think_s;
    if (!last_robot.empty() && request->robot_id != last_robot) think += switching_cost_s_;
    last_robot = request->robot_id;
    // Think on the wall clock, but give up as soon as the request is withdrawn or we are stopped.
    while (!stop_ && core::WallSeconds() - started < think && client_.IsOpen(request->request_id)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (stop_) return;
    if (core::Status answered = client_.Answer(request->request_id, id_, decision->answer);
        !answered.ok()) {
      spdlog::info("operator {}: {}", id_, answered.message());
    } else {
      ++answered_;
    }
    busy_ns_ += static_cast<int64_t>((core::WallSeconds() - started) * 1e9);
  }
}

}  // namespace gf::orchestrator

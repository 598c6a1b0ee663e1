// RemoteGuidance: high-level actions from an operator somewhere else - a person at the queue
// terminal or the synthetic operator in the orchestrator - reached through a GuidanceChannel. Each
// Next() sends the observation and waits (wall clock) for the answer, a withdrawal, a cancel or the
// end of the robot's time; the wait is the robot's idle time. With a CPU budget clock the wait is
// reported as extra decision time, so it counts inside T_overall as the paper has it; with the wall
// clock it is already in the call's measured time.
#pragma once

#include <string>

#include <core/clock.h>
#include <worker/guidance/guidance_source.h>

namespace gf::worker::guidance {

class GuidanceChannel {
 public:
  enum class Outcome { kAnswered, kWithdrawn, kCancelled, kTimedOut };
  struct Reply {
    Outcome outcome = Outcome::kTimedOut;
    bool reach = true;
    std::string object;  // by name
    core::Vec2 target{0.0, 0.0};
    std::string operator_id;
    std::string reason;  // for withdrawals
  };
  virtual ~GuidanceChannel() = default;
  // Publishes the request and blocks until a reply; `timeout_s` bounds the wait.
  virtual Reply Ask(const Observation& observation, const std::string& observation_json,
                    double timeout_s) = 0;
};

class RemoteGuidance : public GuidanceSource {
 public:
  RemoteGuidance(GuidanceChannel& channel, core::BudgetClock clock)
      : channel_(channel), clock_(clock) {}

  std::string Name() const override { return "operator"; }
  std::vector<std::pair<std::string, std::string>> Parameters() const override { return {}; }
  Decision Next(const Observation& observation) override;
  double WaitingTime() const override { return waiting_s_; }

 private:
  GuidanceChannel& channel_;
  core::BudgetClock clock_;
  double waiting_s_ = 0.0;
};

}  // namespace gf::worker::guidance

// AutomaticOperator: an operator that is a program (the synthetic operator): on its own thread it
// takes the head request, claims it, asks `decide` for the answer and the time a person would take,
// waits that long on the wall clock (so the robots really wait), and answers. Serving a different
// robot than the last one adds `switching_cost_s`. Stops when destroyed.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <thread>

#include <orchestrator/operator_client.h>

namespace gf::orchestrator {

struct AutomaticDecision {
  OperatorAnswer answer;
  double think_s = 0.0;
};

using DecideFn = std::function<core::Result<AutomaticDecision>(const operator_queue::Request&)>;

class AutomaticOperator {
 public:
  AutomaticOperator(OperatorClient& client, std::string operator_id, DecideFn decide,
                    double switching_cost_s);
  ~AutomaticOperator();

  const std::string& id() const { return id_; }
  // Busy time: from claim to answer, summed (s).
  double busy_s() const { return static_cast<double>(busy_ns_.load()) * 1e-9; }
  int answered() const { return answered_.load(); }

 private:
  void Loop();

  OperatorClient& client_;
  std::string id_;
  DecideFn decide_;
  double switching_cost_s_;
  std::atomic<bool> stop_{false};
  std::atomic<int64_t> busy_ns_{0};
  std::atomic<int> answered_{0};
  std::thread thread_;
};

}  // namespace gf::orchestrator

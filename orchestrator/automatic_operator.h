// AutomaticOperator: an operator that is a program (the synthetic operator): on its own thread it
// takes the head request, claims it, asks `decide` for the answer and the time a person would take,
// waits that long on the wall clock (so the robots really wait), and answers. Serving a different
// robot than the last one adds `switching_cost_s`. Stops when destroyed.
//
// A look-ahead gives way. While it thinks on a look-ahead (Request::ahead: its robot is still busy
// with its current action), the operator looks at the queue every kGiveWayPoll_s; when a robot
// waits for an action nobody is deciding (the queue's head is claimable, neither a look-ahead nor
// put off) and the look-ahead's own robot does not wait for it yet, it gives the look-ahead back in
// its place (OperatorClient::GiveBack) and goes to the waiting robot, as a person called away
// would. It keeps what it decided and how long it thought: taking that look-ahead again, it thinks
// only the rest (plus the switching cost, as for any other robot). The queue records each claim's
// time alone (the row's claim is the last one), so a look-ahead's recorded operator time leaves out
// what was thought before it was given back; given_back_s() has that time (with the switching
// costs), and so does busy_s().
#pragma once

#include <atomic>
#include <functional>
#include <map>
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
  // Busy time: from each claim to its answer or give-back, summed (s).
  double busy_s() const { return static_cast<double>(busy_ns_.load()) * 1e-9; }
  int answered() const { return answered_.load(); }
  // Look-aheads given back to serve a robot that waited, and the time they were held before (s,
  // switching costs included).
  int given_back() const { return given_back_.load(); }
  double given_back_s() const { return static_cast<double>(given_back_ns_.load()) * 1e-9; }

  static constexpr double kGiveWayPoll_s = 0.1;

 private:
  // A look-ahead this operator gave back: what it decided, and how long it had thought (s).
  struct Interrupted {
    AutomaticDecision decision;
    double thought_s = 0.0;
  };

  // The thread: ServeOne until stopped.
  void Loop();
  // Takes the next request it may serve, thinks on it (or takes back what it thought before) and
  // answers it, or gives a look-ahead back; `last_robot` is the robot it served last.
  void ServeOne(std::string& last_robot);
  // Whether a robot waits for a request nobody holds while `ahead_id`, this operator's look-ahead,
  // is not waited for yet.
  bool ARobotWaitsElsewhere(const std::string& ahead_id);

  OperatorClient& client_;
  std::string id_;
  DecideFn decide_;
  double switching_cost_s_;
  std::atomic<bool> stop_{false};
  std::atomic<int64_t> busy_ns_{0};
  std::atomic<int> answered_{0};
  std::atomic<int> given_back_{0};
  std::atomic<int64_t> given_back_ns_{0};
  // Only the operator's thread touches it; an entry goes when its request is answered or closes.
  std::map<std::string, Interrupted> interrupted_;
  // The request it has claimed and not yet answered or given back ("" when none); the thread's.
  std::string holding_;
  std::thread thread_;
};

}  // namespace gf::orchestrator

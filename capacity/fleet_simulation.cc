#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <string>
#include <unordered_map>
#include <vector>

#include <capacity/fleet_simulation.h>

#include <core/random.h>
#include <operator_queue/operator_queue.h>

namespace gf::capacity {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

int64_t Ns(double s) { return std::llround(s * 1e9); }

// Linear interpolation between the order statistics; 0 for no values.
double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto low = static_cast<size_t>(std::floor(at));
  const size_t high = std::min(low + 1, v.size() - 1);
  return v[low] + (v[high] - v[low]) * (at - static_cast<double>(low));
}

class Simulation {
 public:
  Simulation(const Workload& workload, const SimulationOptions& options)
      : w_(workload),
        o_(options),
        rng_(options.seed),
        queue_(operator_queue::QueueOptions{
            .claim_timeout_ns = std::numeric_limits<int64_t>::max() / 4,
            .policy = options.policy,
            .prior_service_s = 10.0}) {
    for (int i = 0; i < o_.robots; ++i) robots_.push_back(Robot{.id = "r" + std::to_string(i + 1)});
    for (int i = 0; i < o_.operators; ++i) {
      operators_.push_back(Operator{.id = "o" + std::to_string(i + 1)});
    }
  }

  SimulationResult Run() {
    if (o_.groups > 0) {
      groups_left_ = o_.groups;
      StartGroup();
    } else {
      const WorkloadSummary s = Summarize(w_);
      const double run_s = std::max(1e-3, s.work_per_run_s + s.requests_per_run * s.interaction_s);
      window_from_s_ = o_.warmup_runs * run_s;
      window_to_s_ =
          window_from_s_ + run_s * std::max(3.0, static_cast<double>(o_.measured_runs) / o_.robots);
      for (size_t r = 0; r < robots_.size(); ++r) {
        Schedule(rng_.Uniform(0.0, run_s), EventKind::kRobotStarts, static_cast<int>(r));
      }
    }
    while (o_.groups > 0 || now_ < window_to_s_ || measuring_ > 0) {
      const double rate = Rate();
      const double work_at = work_.empty() ? kNever : now_ + (work_.top().target - v_) / rate;
      const double event_at = events_.empty() ? kNever : events_.top().at;
      const double at = std::max(now_, std::min(work_at, event_at));
      if (at == kNever) break;
      v_ += (at - now_) * rate;
      now_ = at;
      if (work_at <= event_at) {
        const int robot = work_.top().robot;
        work_.pop();
        WorkDone(robot);
      } else {
        const Event e = events_.top();
        events_.pop();
        Handle(e);
      }
    }
    return Result();
  }

 private:
  struct Robot {
    std::string id;
    const RunScript* script = nullptr;
    size_t segment = 0;
    bool measured = false;  // this run counts
    double asked_s = 0.0;
    double idle_s = 0.0;
    double paper_idle_s = 0.0;
  };
  enum class OperatorState { kFree, kPickingUp, kDeciding };
  struct Operator {
    std::string id;
    OperatorState state = OperatorState::kFree;
    size_t sample = 0;  // the pickup and decision times it draws, one recorded answer's
    std::string request_id{};
  };
  enum class EventKind { kRobotStarts, kOperatorPicksUp, kOperatorAnswers };
  struct Event {
    double at = 0.0;
    uint64_t order = 0;  // ties go in the order they were scheduled
    EventKind kind = EventKind::kRobotStarts;
    int index = 0;
    bool operator>(const Event& other) const {
      return at != other.at ? at > other.at : order > other.order;
    }
  };
  // A robot's work ends when the work clock (CPU seconds each working robot has had) reaches
  // `target`.
  struct Work {
    double target = 0.0;
    int robot = 0;
    bool operator>(const Work& other) const {
      return target != other.target ? target > other.target : robot > other.robot;
    }
  };

  double Rate() const {
    if (o_.cores <= 0 || working_ <= o_.cores) return 1.0;
    return static_cast<double>(o_.cores) / static_cast<double>(working_);
  }

  void Schedule(double at, EventKind kind, int index) {
    events_.push(Event{.at = at, .order = order_++, .kind = kind, .index = index});
  }

  void Handle(const Event& e) {
    switch (e.kind) {
      case EventKind::kRobotStarts:
        StartRun(e.index);
        break;
      case EventKind::kOperatorPicksUp:
        PickUp(e.index);
        break;
      case EventKind::kOperatorAnswers:
        Answer(e.index);
        break;
    }
  }

  void StartGroup() {
    --groups_left_;
    running_in_group_ = static_cast<int>(robots_.size());
    for (size_t r = 0; r < robots_.size(); ++r) StartRun(static_cast<int>(r));
  }

  void StartRun(int r) {
    Robot& robot = robots_[static_cast<size_t>(r)];
    robot.script = &w_.runs[rng_.Below(w_.runs.size())];
    robot.segment = 0;
    robot.idle_s = robot.paper_idle_s = 0.0;
    robot.measured = o_.groups > 0 || (now_ >= window_from_s_ && now_ < window_to_s_);
    if (robot.measured) {
      ++measuring_;
      first_start_s_ = std::min(first_start_s_, now_);
    }
    StartWork(r);
  }

  void StartWork(int r) {
    const Robot& robot = robots_[static_cast<size_t>(r)];
    work_.push(Work{.target = v_ + robot.script->work_s[robot.segment], .robot = r});
    ++working_;
  }

  void WorkDone(int r) {
    --working_;
    Robot& robot = robots_[static_cast<size_t>(r)];
    if (robot.segment + 1 < robot.script->work_s.size()) {
      Ask(r);
      return;
    }
    if (robot.measured) {
      --measuring_;
      ++runs_;
      successes_ += robot.script->success ? 1 : 0;
      idle_sum_s_ += robot.idle_s;
      paper_idle_sum_s_ += robot.paper_idle_s;
      last_end_s_ = now_;
    }
    if (o_.groups > 0) {
      if (--running_in_group_ == 0 && groups_left_ > 0) StartGroup();
    } else if (now_ < window_to_s_) {
      StartRun(r);
    }
  }

  void Ask(int r) {
    Robot& robot = robots_[static_cast<size_t>(r)];
    robot.asked_s = now_;
    operator_queue::Request request;
    request.request_id = "q" + std::to_string(++requests_);
    request.robot_id = robot.id;
    request.created_ns = Ns(now_);
    asker_[request.request_id] = r;
    (void)queue_.Add(std::move(request));
    ++unclaimed_;
    longest_queue_ = std::max(longest_queue_, unclaimed_);
    WakeOperators();
  }

  // As many free operators as there are requests nobody is picking up start to pick one up.
  void WakeOperators() {
    for (size_t i = 0; i < operators_.size() && picking_up_ < unclaimed_; ++i) {
      Operator& op = operators_[i];
      if (op.state != OperatorState::kFree) continue;
      op.state = OperatorState::kPickingUp;
      op.sample = rng_.Below(w_.decision_s.size());
      ++picking_up_;
      const double pickup = op.sample < w_.pickup_s.size() ? w_.pickup_s[op.sample] : 0.0;
      Schedule(now_ + pickup, EventKind::kOperatorPicksUp, static_cast<int>(i));
    }
  }

  void PickUp(int i) {
    Operator& op = operators_[static_cast<size_t>(i)];
    --picking_up_;
    const auto head = queue_.Head(Ns(now_));
    if (!head || !queue_.Claim(head->request_id, op.id, Ns(now_)).ok()) {
      op.state = OperatorState::kFree;
      return;
    }
    --unclaimed_;
    op.state = OperatorState::kDeciding;
    op.request_id = head->request_id;
    Schedule(now_ + w_.decision_s[op.sample], EventKind::kOperatorAnswers, i);
  }

  void Answer(int i) {
    Operator& op = operators_[static_cast<size_t>(i)];
    (void)queue_.Answer(op.request_id, op.id, Ns(now_));
    const double decision = w_.decision_s[op.sample];
    if (o_.groups > 0 || (now_ >= window_from_s_ && now_ < window_to_s_)) busy_s_ += decision;
    op.state = OperatorState::kFree;
    const auto asker = asker_.find(op.request_id);
    const int r = asker->second;
    asker_.erase(asker);
    Robot& robot = robots_[static_cast<size_t>(r)];
    const double wait = now_ - robot.asked_s;
    if (robot.measured) waits_.push_back(wait);
    robot.idle_s += wait;
    robot.paper_idle_s += std::max(0.0, wait - decision);
    ++robot.segment;
    StartWork(r);
    WakeOperators();
  }

  SimulationResult Result() const {
    SimulationResult out;
    out.runs = runs_;
    out.successes = successes_;
    out.requests = static_cast<int>(requests_);
    if (runs_ > 0) {
      out.idle_per_run_s = idle_sum_s_ / runs_;
      out.paper_idle_per_run_s = paper_idle_sum_s_ / runs_;
    }
    out.wait_p50_s = Percentile(waits_, 0.5);
    out.wait_p90_s = Percentile(waits_, 0.9);
    out.wait_max_s = Percentile(waits_, 1.0);
    if (o_.groups > 0) {
      out.elapsed_s = runs_ > 0 ? last_end_s_ - first_start_s_ : 0.0;
    } else {
      out.elapsed_s = window_to_s_ - window_from_s_;
    }
    if (out.elapsed_s > 0.0) {
      out.utilisation = busy_s_ / (out.elapsed_s * static_cast<double>(operators_.size()));
      out.successes_per_hour = successes_ * 3600.0 / out.elapsed_s;
    }
    out.longest_queue = longest_queue_;
    return out;
  }

  const Workload& w_;
  SimulationOptions o_;
  core::Rng rng_;
  operator_queue::OperatorQueue queue_;
  std::vector<Robot> robots_;
  std::vector<Operator> operators_;
  std::priority_queue<Event, std::vector<Event>, std::greater<>> events_;
  std::priority_queue<Work, std::vector<Work>, std::greater<>> work_;
  std::unordered_map<std::string, int> asker_;  // open request -> its robot
  double now_ = 0.0;
  double v_ = 0.0;  // the work clock
  uint64_t order_ = 0;
  int working_ = 0;
  int unclaimed_ = 0;
  int picking_up_ = 0;
  int groups_left_ = 0;
  int running_in_group_ = 0;
  double window_from_s_ = 0.0;  // open fleets: runs starting within [from, to) are measured
  double window_to_s_ = 0.0;
  int measuring_ = 0;  // measured runs not yet ended
  // Figures.
  uint64_t requests_ = 0;
  int runs_ = 0;
  int successes_ = 0;
  double idle_sum_s_ = 0.0;
  double paper_idle_sum_s_ = 0.0;
  double busy_s_ = 0.0;
  double first_start_s_ = kNever;
  double last_end_s_ = 0.0;
  int longest_queue_ = 0;
  std::vector<double> waits_;
};

}  // namespace

SimulationResult Simulate(const Workload& workload, const SimulationOptions& options) {
  return Simulation(workload, options).Run();
}

}  // namespace gf::capacity

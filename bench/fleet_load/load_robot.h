// LoadRobot: a robot on the real wire whose work is a replay of recorded runs (RunTrace): it
// announces itself (and again every 2 s while idle, as a worker does), takes the jobs the
// orchestrator assigns, and for each replays one recorded run - a status at every state change and
// once a second within one, pose samples at 20 a second while executing, a guidance request where
// the run asked (then it waits for the real answer), an action report after the action it was
// given, and the recorded result at the end. It plans nothing: it is the traffic of a robot, for
// bench/fleet-load. All its state is touched on the EventLoop's thread only.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include <core/random.h>
#include <idl/bus.h>

#include "event_loop.h"
#include "run_trace.h"

namespace gf::bench {

// What every robot of the load did, summed (thread-safe).
struct LoadCounters {
  std::atomic<uint64_t> jobs{0}, results{0}, requests{0}, answers{0}, statuses{0}, poses{0},
      actions{0}, hellos{0}, cancels{0}, publish_errors{0};
  // Each request as it was published: its id and the Unix time (ns). Written on the EventLoop's
  // thread only; read once the loop has quit.
  std::vector<std::pair<std::string, int64_t>> published;
};

class LoadRobot {
 public:
  // `bus` speaks as robot `robot_id`, not started; `traces` outlives the robot.
  LoadRobot(std::string robot_id, std::unique_ptr<idl::Bus> bus, EventLoop& loop,
            const std::vector<RunTrace>& traces, uint64_t seed, LoadCounters& counters);
  // Subscribes, starts the bus and says hello.
  core::Status Start();
  // Stops scheduling anything new (its pending work becomes no-ops).
  void Stop() { stopped_ = true; }
  const std::string& id() const { return id_; }

 private:
  void OnJob(const idl::JobAssignment& job);
  void OnAnswer(const idl::GuidanceAnswer& answer);
  void OnCancel(const idl::JobCancel& cancel);
  void Hello();
  void BeginSegment();
  void Tick(uint64_t generation, double until_s);
  void EndJob(bool publish_result);
  void PublishStatus(core::RobotState state, const std::string& phase);
  void PublishPose();
  void Ask();
  void ReportAction();
  template <typename M>
  void Send(M message);

  std::string id_;
  std::unique_ptr<idl::Bus> bus_;
  EventLoop& loop_;
  const std::vector<RunTrace>& traces_;
  core::Rng rng_;
  LoadCounters& counters_;
  std::atomic<bool> stopped_{false};

  // The job being replayed (loop thread only). `generation_` moves on with every job and segment,
  // so that work scheduled for an earlier one does nothing.
  uint64_t generation_ = 0;
  std::string job_id_;
  const RunTrace* trace_ = nullptr;
  size_t segment_ = 0;
  double used_s_ = 0.0, budget_s_ = 0.0;
  uint32_t actions_ = 0, requests_ = 0;
  nlohmann::json observation_;  // the job's scene at its start, as a request's observation
  std::vector<double> objects_xy_;
  double robot_x_ = 0.0, robot_y_ = 0.0, robot_yaw_ = 0.0;
  std::string open_request_;    // the request waiting for an answer
  nlohmann::json last_answer_;  // the action to report after it has been executed
  std::string answered_request_;
};

}  // namespace gf::bench

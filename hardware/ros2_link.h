// Ros2Link: a worker's connection to one real robot over ROS 2 topics (hardware/topics.h), for as
// long as the worker runs: the cmd_vel publisher, the motion-capture subscriptions, the emergency
// stop and the set-up requests. It is the worker's RobotProvider for the "ros2" backend: each job
// gets a Ros2Robot bound to the job's scene.
//
// Safety on this side: every command is clamped to the velocity limits; the emergency stop (a true
// on /NS/estop) sends a zero velocity from the DDS thread at once and halts the robot and the
// worker until a false arrives. The robot's own watchdog stops it when commands stop coming.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <core/status.h>
#include <hardware/execution_monitor.h>
#include <hardware/motion_capture.h>
#include <hardware/topics.h>
#include <idl/dds_bus.h>
#include <idl/ros2.h>
#include <sim/world.h>
#include <worker/node/robot_provider.h>

namespace gf::hardware {

struct Ros2Options {
  std::string ns;                // the robot's namespace: topics /NS/...
  idl::DdsOptions dds;           // the robot's ROS 2 domain (ROS_DOMAIN_ID)
  double mocap_timeout_s = 0.5;  // older motion capture than this pauses the robot
  double command_rate_hz = 50.0;
  double max_linear_m_s = 0.1;  // per component, as the planner's control bounds
  double max_angular_rad_s = 0.1;
  MonitorLimits monitor;
  double setup_tolerance_m = 0.05;  // how near its start pose each object must be for a job
  double settle_s = 0.3;            // after each execution, before the state is read
};

// "" when the options are usable, else what is wrong.
std::string CheckOptions(const Ros2Options& options);

class Ros2Link : public worker::node::RobotProvider {
 public:
  static core::Result<std::unique_ptr<Ros2Link>> Create(const Ros2Options& options);
  ~Ros2Link() override;

  // RobotProvider
  std::string_view Backend() const override { return "ros2"; }
  core::Result<std::unique_ptr<worker::grtc::RobotBackend>> ForJob(
      const sim::WorldModel& model, const std::atomic<bool>& cancel) override;
  worker::node::RobotHealth Health() const override;

  // For the robots it makes. Motion capture's arrival times are on core::WallSeconds().
  const Ros2Options& options() const { return options_; }
  const RobotTopics& topics() const { return topics_; }
  const MotionCapture& mocap() const { return mocap_; }
  // Subscribes the motion capture of these bodies (once per body).
  core::Status Track(const std::vector<std::string>& bodies);
  // Publishes `control` clamped to the velocity limits; nothing while halted.
  void Command(const sim::RobotControl& control);
  // Publishes a zero velocity.
  void Stop();
  // Publishes the set-up request `request_id` for `scene`.
  void RequestSetup(const std::string& request_id, const core::Scene& scene);
  bool halted() const { return halted_; }
  // The fault operators see; empty clears it.
  void SetFault(std::string fault);
  // The bodies the running job needs; Health() reports them stale or missing even while the job
  // waits for its operator. Empty: no job.
  void SetJobBodies(std::vector<std::string> bodies);

 private:
  explicit Ros2Link(Ros2Options options);

  Ros2Options options_;
  RobotTopics topics_;
  std::unique_ptr<idl::ros2::Node> node_;
  std::unique_ptr<idl::ros2::Publisher<idl::ros2::Twist>> cmd_vel_;
  std::unique_ptr<idl::ros2::Publisher<idl::ros2::String>> setup_;
  MotionCapture mocap_;
  std::atomic<bool> halted_{false};
  mutable std::mutex mutex_;
  std::set<std::string> tracked_;
  std::vector<std::string> job_bodies_;
  std::string fault_;
};

}  // namespace gf::hardware

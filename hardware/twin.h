// Twin: a stand-in for a physical robot and its motion capture behind the same ROS 2 topics
// (`guidefleet twin`). MuJoCo runs the scene in real time with perturbed physics: each object's
// friction and mass are scaled by factors drawn uniformly from the given ranges (seeded, logged
// with the seed). It obeys /NS/cmd_vel (clamped to its own velocity limits), publishes every
// body's pose on /NS/mocap/<body>/pose at the motion-capture rate (objects with Gaussian noise
// on x and y), stops when no command came for the watchdog's time, halts on a true on /NS/estop
// until a false, and resets to the scene a worker sends on /NS/setup (new draws of the factors).
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <core/random.h>
#include <core/scene.h>
#include <core/status.h>
#include <hardware/topics.h>
#include <idl/dds_bus.h>
#include <idl/ros2.h>
#include <sim/world.h>

namespace gf::hardware {

struct ScaleRange {
  double min = 1.0;
  double max = 1.0;
};
// "A:B" (A <= B, both positive) or "A" (A:A).
core::Result<ScaleRange> ParseScaleRange(const std::string& text);

struct TwinOptions {
  std::string ns;
  idl::DdsOptions dds;
  core::Scene scene;
  ScaleRange friction_scale;
  ScaleRange mass_scale;
  double pose_noise_m = 0.0;
  uint64_t seed = 1;
  double mocap_rate_hz = 120.0;  // OptiTrack's usual rate
  double watchdog_s = 0.2;
  double max_linear_m_s = 0.1;
  double max_angular_rad_s = 0.1;
};

struct TwinStats {
  uint64_t ticks = 0;
  uint64_t commands = 0;        // cmd_vel messages received
  uint64_t watchdog_stops = 0;  // times the watchdog stopped a moving robot
  uint64_t estops = 0;          // emergency stops received
  uint64_t resets = 0;          // set-ups received and applied
  uint64_t violations = 0;      // physics steps that broke a validity rule
};

class Twin {
 public:
  static core::Result<std::unique_ptr<Twin>> Create(const TwinOptions& options);
  ~Twin();

  // Runs in real time until `stop` reads true.
  void Run(const std::atomic<bool>& stop);
  TwinStats stats() const;
  bool halted() const { return halted_; }
  // What the twin logs and prints about its perturbation ("o1 friction x1.21 mass x0.93, ...").
  std::string Describe() const;

 private:
  explicit Twin(TwinOptions options);
  core::Status Reset(const core::Scene& scene);
  void PublishMocap();
  sim::RobotControl CurrentCommand(double now_s);

  TwinOptions options_;
  RobotTopics topics_;
  core::Rng rng_;
  std::unique_ptr<sim::WorldModel> model_;
  std::unique_ptr<sim::World> world_;
  std::string perturbation_;
  std::unique_ptr<idl::ros2::Node> node_;
  std::map<std::string, std::unique_ptr<idl::ros2::Publisher<idl::ros2::PoseStamped>>> mocap_;

  mutable std::mutex mutex_;  // guards what the DDS thread hands over
  sim::RobotControl command_;
  double command_s_ = -1e9;  // when the last command arrived
  std::optional<core::Scene> pending_setup_;
  std::string last_setup_;  // the id of the last set-up request taken
  std::atomic<bool> halted_{false};
  bool moving_ = false;
  TwinStats stats_;
};

}  // namespace gf::hardware

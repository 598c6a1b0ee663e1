#include <algorithm>
#include <chrono>
#include <cmath>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <core/clock.h>
#include <hardware/ros2_link.h>
#include <hardware/ros2_robot.h>
#include <sim/scene_json.h>

namespace gf::hardware {

std::string CheckOptions(const Ros2Options& o) {
  if (std::string problem = CheckNamespace(o.ns); !problem.empty()) return problem;
  if (!(o.mocap_timeout_s > 0.0)) return "the motion-capture timeout must be positive";
  if (!(o.command_rate_hz >= 5.0 && o.command_rate_hz <= 1000.0))
    return "the command rate must be within [5, 1000] Hz";
  if (!(o.max_linear_m_s > 0.0) || !(o.max_angular_rad_s > 0.0))
    return "the velocity limits must be positive";
  return "";
}

Ros2Link::Ros2Link(Ros2Options options) : options_(std::move(options)), topics_{options_.ns} {}

Ros2Link::~Ros2Link() {
  if (cmd_vel_) Stop();
  node_.reset();  // its DDS thread calls into the members below: it goes first
}

core::Result<std::unique_ptr<Ros2Link>> Ros2Link::Create(const Ros2Options& options) {
  if (std::string problem = CheckOptions(options); !problem.empty())
    return core::Status::Error(problem);
  std::unique_ptr<Ros2Link> link(new Ros2Link(options));
  auto node = idl::ros2::Node::Create(options.dds);
  if (!node.ok()) return node.status();
  link->node_ = std::move(node).value();
  auto cmd_vel =
      link->node_->Advertise<idl::ros2::Twist>(link->topics_.cmd_vel(), idl::ros2::Qos::kDefault);
  if (!cmd_vel.ok()) return cmd_vel.status();
  link->cmd_vel_ = std::move(cmd_vel).value();
  auto setup =
      link->node_->Advertise<idl::ros2::String>(link->topics_.setup(), idl::ros2::Qos::kDefault);
  if (!setup.ok()) return setup.status();
  link->setup_ = std::move(setup).value();
  Ros2Link* self = link.get();
  // Pressed or released, on any writer's word: a latched one (transient local) also reaches a
  // link made while the stop is pressed, which then starts halted.
  auto on_estop = [self](const idl::ros2::Bool& m) {
    // Halted first (Command sends nothing from here on), once however many readers hear it.
    if (self->halted_.exchange(m.data) == m.data) return;
    if (m.data) {
      self->Stop();
      spdlog::warn("emergency stop on {}: robot halted", self->topics_.estop());
    } else {
      spdlog::info("emergency stop released on {}", self->topics_.estop());
    }
  };
  for (idl::ros2::Qos qos : {idl::ros2::Qos::kDefault, idl::ros2::Qos::kLatched}) {
    if (auto s = link->node_->Subscribe<idl::ros2::Bool>(link->topics_.estop(), qos, on_estop);
        !s.ok())
      return s;
  }
  if (auto s = link->Track({std::string(kEndEffectorBody)}); !s.ok()) return s;
  return link;
}

core::Status Ros2Link::Track(const std::vector<std::string>& bodies) {
  for (const std::string& body : bodies) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!tracked_.insert(body).second) continue;
    }
    auto s = node_->Subscribe<idl::ros2::PoseStamped>(
        topics_.mocap(body), idl::ros2::Qos::kSensorData,
        [this, body](const idl::ros2::PoseStamped& m) {
          const bool finite = std::isfinite(m.position.x) && std::isfinite(m.position.y) &&
                              std::isfinite(m.position.z) && std::isfinite(m.orientation.w) &&
                              std::isfinite(m.orientation.x) && std::isfinite(m.orientation.y) &&
                              std::isfinite(m.orientation.z);
          if (finite) mocap_.Update(body, SampleFromPose(m, core::WallSeconds()));
        });
    if (!s.ok()) return s;
  }
  return core::Status::Ok();
}

void Ros2Link::Command(const sim::RobotControl& c) {
  if (halted_) return;
  const double v = options_.max_linear_m_s, w = options_.max_angular_rad_s;
  idl::ros2::Twist twist;
  twist.linear.x = std::clamp(c.vx, -v, v);
  twist.linear.y = std::clamp(c.vy, -v, v);
  twist.angular.z = std::clamp(c.wz, -w, w);
  if (auto s = cmd_vel_->Publish(twist); !s.ok()) spdlog::error("cmd_vel: {}", s.message());
}

void Ros2Link::Stop() {
  if (auto s = cmd_vel_->Publish(idl::ros2::Twist{}); !s.ok())
    spdlog::error("cmd_vel: {}", s.message());
}

void Ros2Link::RequestSetup(const std::string& request_id, const core::Scene& scene) {
  const nlohmann::json request = {{"request", request_id},
                                  {"scene", nlohmann::json::parse(sim::WriteSceneJson(scene))}};
  if (auto s = setup_->Publish({request.dump()}); !s.ok()) spdlog::error("setup: {}", s.message());
}

void Ros2Link::SetFault(std::string fault) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (fault != fault_ && !fault.empty()) spdlog::warn("{}: {}", options_.ns, fault);
  fault_ = std::move(fault);
}

void Ros2Link::SetJobBodies(std::vector<std::string> bodies) {
  const std::lock_guard<std::mutex> lock(mutex_);
  job_bodies_ = std::move(bodies);
}

worker::node::RobotHealth Ros2Link::Health() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (halted_) return {true, topics_.estop_fault()};
  if (fault_.empty() && !job_bodies_.empty()) {
    const Freshness fresh =
        mocap_.Check(job_bodies_, core::WallSeconds(), options_.mocap_timeout_s);
    if (!fresh.ok()) return {false, fresh.Describe()};
  }
  return {false, fault_};
}

core::Result<std::unique_ptr<worker::grtc::RobotBackend>> Ros2Link::ForJob(
    const sim::WorldModel& model, const std::atomic<bool>& cancel) {
  std::vector<std::string> bodies;
  for (const core::SceneObject& o : model.scene().objects) bodies.push_back(o.name);
  if (auto s = Track(bodies); !s.ok()) return s;
  return std::unique_ptr<worker::grtc::RobotBackend>(new Ros2Robot(*this, model, cancel));
}

}  // namespace gf::hardware

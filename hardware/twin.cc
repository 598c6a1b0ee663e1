#include <chrono>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <core/clock.h>
#include <hardware/motion_capture.h>
#include <hardware/twin.h>
#include <sim/physics_settings.h>
#include <sim/scene_json.h>

namespace gf::hardware {

core::Result<ScaleRange> ParseScaleRange(const std::string& text) {
  const size_t colon = text.find(':');
  ScaleRange r;
  try {
    size_t used = 0;
    const std::string a = text.substr(0, colon);
    r.min = std::stod(a, &used);
    if (used != a.size()) throw std::invalid_argument(a);
    r.max = r.min;
    if (colon != std::string::npos) {
      const std::string b = text.substr(colon + 1);
      r.max = std::stod(b, &used);
      if (used != b.size()) throw std::invalid_argument(b);
    }
  } catch (const std::exception&) {
    return core::Status::Error("'" + text + "' is not a scale range: write A:B, as in 0.5:1.5");
  }
  if (!(r.min > 0.0) || !(r.max >= r.min) || !std::isfinite(r.max))
    return core::Status::Error("'" + text + "': a scale range A:B needs 0 < A <= B");
  return r;
}

Twin::Twin(TwinOptions options)
    : options_(std::move(options)), topics_{options_.ns}, rng_(options_.seed) {}

Twin::~Twin() { node_.reset(); }  // its DDS thread calls into the members below

core::Result<std::unique_ptr<Twin>> Twin::Create(const TwinOptions& options) {
  if (std::string problem = CheckNamespace(options.ns); !problem.empty())
    return core::Status::Error(problem);
  if (!(options.mocap_rate_hz >= 1.0 && options.mocap_rate_hz <= 1000.0))
    return core::Status::Error("the motion-capture rate must be within [1, 1000] Hz");
  if (!(options.watchdog_s > 0.0)) return core::Status::Error("the watchdog must be positive");
  if (!(options.pose_noise_m >= 0.0)) return core::Status::Error("the pose noise must be >= 0");
  std::unique_ptr<Twin> twin(new Twin(options));
  auto node = idl::ros2::Node::Create(options.dds);
  if (!node.ok()) return node.status();
  twin->node_ = std::move(node).value();
  auto ee = twin->node_->Advertise<idl::ros2::PoseStamped>(twin->topics_.mocap(kEndEffectorBody),
                                                           idl::ros2::Qos::kSensorData);
  if (!ee.ok()) return ee.status();
  twin->mocap_[std::string(kEndEffectorBody)] = std::move(ee).value();
  if (core::Status s = twin->Reset(options.scene); !s.ok()) return s;
  Twin* self = twin.get();
  using idl::ros2::Qos;
  core::Status s = twin->node_->Subscribe<idl::ros2::Twist>(
      twin->topics_.cmd_vel(), Qos::kSensorData, [self](const idl::ros2::Twist& m) {
        if (!std::isfinite(m.linear.x) || !std::isfinite(m.linear.y) || !std::isfinite(m.angular.z))
          return;
        const std::lock_guard<std::mutex> lock(self->mutex_);
        self->command_ = {m.linear.x, m.linear.y, m.angular.z};
        self->command_s_ = core::WallSeconds();
        ++self->stats_.commands;
      });
  // Any writer's stop, and a latched one pressed before the twin started.
  auto on_estop = [self](const idl::ros2::Bool& m) {
    if (self->halted_.exchange(m.data) == m.data) return;  // once, whichever reader hears it
    if (m.data) {
      const std::lock_guard<std::mutex> lock(self->mutex_);
      ++self->stats_.estops;
      spdlog::warn("emergency stop: halted");
    } else {
      spdlog::info("emergency stop released");
    }
  };
  for (Qos qos : {Qos::kSensorData, Qos::kLatched}) {
    if (s.ok()) s = twin->node_->Subscribe<idl::ros2::Bool>(twin->topics_.estop(), qos, on_estop);
  }
  if (s.ok()) {
    s = twin->node_->Subscribe<idl::ros2::String>(
        twin->topics_.setup(), Qos::kSensorData, [self](const idl::ros2::String& m) {
          const nlohmann::json request = nlohmann::json::parse(m.data, nullptr, false);
          if (!request.is_object() || !request.contains("request") || !request.contains("scene") ||
              !request["request"].is_string()) {
            spdlog::error("ignoring a set-up request that is not {{\"request\", \"scene\"}}");
            return;
          }
          const std::string id = request["request"].get<std::string>();
          sim::SceneParse parse = sim::ParseSceneJson(request["scene"].dump());
          if (!parse.scene) {
            spdlog::error("ignoring set-up request {}: {}", id,
                          sim::FormatProblems(parse.problems, "scene"));
            return;
          }
          const std::lock_guard<std::mutex> lock(self->mutex_);
          if (id == self->last_setup_) return;  // repeated until the shelf matches: once is enough
          self->last_setup_ = id;
          self->pending_setup_ = std::move(*parse.scene);
        });
  }
  if (!s.ok()) return s;
  return twin;
}

core::Status Twin::Reset(const core::Scene& scene) {
  core::Scene perturbed = scene;
  std::vector<std::string> perturbations;
  for (core::SceneObject& o : perturbed.objects) {
    const double f = rng_.Uniform(options_.friction_scale.min, options_.friction_scale.max);
    const double m = rng_.Uniform(options_.mass_scale.min, options_.mass_scale.max);
    o.friction = o.surface_friction() * f;
    o.mass *= m;
    perturbations.push_back(fmt::format("{} friction x{:.2f} mass x{:.2f}", o.name, f, m));
  }
  const std::string described = fmt::format("{}", fmt::join(perturbations, ", "));
  auto model = sim::WorldModel::Create(perturbed, sim::PhysicsSettings::Fast());
  if (!model.ok()) return model.status();
  world_.reset();
  model_ = std::move(model).value();
  world_ = std::make_unique<sim::World>(*model_);
  perturbation_ = described;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    command_s_ = -1e9;  // set up anew, standing still: commands from before do not carry over
  }
  for (const core::SceneObject& o : scene.objects) {
    if (mocap_.count(o.name) != 0) continue;
    auto p = node_->Advertise<idl::ros2::PoseStamped>(topics_.mocap(o.name),
                                                      idl::ros2::Qos::kSensorData);
    if (!p.ok()) return p.status();
    mocap_[o.name] = std::move(p).value();
  }
  spdlog::info("twin {}: scene {} (seed {}): {}", options_.ns, scene.name, options_.seed,
               described);
  return core::Status::Ok();
}

std::string Twin::Describe() const { return perturbation_; }

TwinStats Twin::stats() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

sim::RobotControl Twin::CurrentCommand(double now_s) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const bool fresh = now_s - command_s_ <= options_.watchdog_s;
  if (halted_ || !fresh) {
    if (moving_ && !halted_) ++stats_.watchdog_stops;
    moving_ = false;
    return {};
  }
  const double v = options_.max_linear_m_s, w = options_.max_angular_rad_s;
  sim::RobotControl c{std::clamp(command_.vx, -v, v), std::clamp(command_.vy, -v, v),
                      std::clamp(command_.wz, -w, w)};
  moving_ = c.vx != 0.0 || c.vy != 0.0 || c.wz != 0.0;
  return c;
}

void Twin::PublishMocap() {
  const idl::ros2::Time stamp = idl::ros2::TimeFromUnixNs(core::UnixTimeNs());
  const std::string frame(kWorldFrame);
  const core::Pose2 ee = world_->RobotPose();
  idl::ros2::PoseStamped m;
  m.stamp = stamp;
  m.frame_id = frame;
  m.position = {ee.x, ee.y, model_->scene().shelf.surface_z + 0.05};
  m.orientation = YawQuaternion(ee.yaw);
  mocap_.at(std::string(kEndEffectorBody))->Publish(m);
  for (size_t i = 0; i < model_->object_count(); ++i) {
    const sim::Placement p = world_->ObjectPlacement(i);
    m.position = {p.x + options_.pose_noise_m * rng_.Normal(),
                  p.y + options_.pose_noise_m * rng_.Normal(), p.z};
    m.orientation = {p.qx, p.qy, p.qz, p.qw};
    mocap_.at(model_->scene().objects[i].name)->Publish(m);
  }
}

void Twin::Run(const std::atomic<bool>& stop) {
  const double tick = 1.0 / options_.mocap_rate_hz;
  const double start = core::WallSeconds();
  double simulated = 0.0;
  for (uint64_t k = 0; !stop; ++k) {
    std::optional<core::Scene> setup;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      setup.swap(pending_setup_);
    }
    if (setup) {
      if (core::Status s = Reset(*setup); !s.ok()) {
        spdlog::error("set-up refused: {}", s.message());
      } else {
        const std::lock_guard<std::mutex> lock(mutex_);
        ++stats_.resets;
      }
    }
    const double now = core::WallSeconds();
    const sim::RobotControl command = CurrentCommand(now);
    // Catch up with the wall clock in whole physics steps (Propagate rounds to whole steps).
    const double dt = model_->settings().timestep_s;
    const double behind = (now - start) - simulated;
    if (behind >= dt) {
      const double steps = std::floor(behind / dt);
      const sim::PropagateResult r = world_->Propagate(command, steps * dt);
      simulated += steps * dt;
      if (!r.validity.ok()) {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (stats_.violations++ % 100 == 0)
          spdlog::warn("twin: {}", r.validity.Describe(model_->scene()));
      }
    }
    PublishMocap();
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      ++stats_.ticks;
    }
    core::SleepUntil(start + static_cast<double>(k + 1) * tick);
  }
}

}  // namespace gf::hardware

// guidefleet worker | twin | estop: one robot on the fleet (simulated, or a real one over ROS 2
// topics), the hardware twin that stands in for a real robot and its motion capture, and the
// emergency stop of a real robot (latched: it reaches robots that join while it is pressed).
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include <fmt/format.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cli/commands.h>
#include <cli/dds_args.h>
#include <cli/positive.h>
#include <cli/stop_signal.h>
#include <core/clock.h>
#include <hardware/ros2_link.h>
#include <hardware/ros_access.h>
#include <hardware/topics.h>
#include <hardware/twin.h>
#include <idl/ros2.h>
#include <sim/builtin_scenes.h>
#include <worker/node/worker_node.h>

namespace gf::cli {
namespace {

// Started by an orchestrator: go when it goes, even if it is killed. False: it is gone already.
bool FollowParent(int64_t parent_pid) {
  if (parent_pid == 0) return true;
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  return getppid() == parent_pid;
}

struct WorkerArgs {
  std::string robot_id;
  std::string backend = "sim";
  DdsArgs dds;
  int64_t parent_pid = 0;
  bool lookahead = false;
  bool speculate = false;
  double time_scale = 1.0;  // a scale model's: its wall clock runs this much slower
  // ros2
  std::string ns;
  std::optional<uint32_t> ros_domain;
  hardware::Ros2Options ros2;
};

int RunWorker(WorkerArgs args) {
  if (!FollowParent(args.parent_pid)) return 0;
  if (args.backend == "ros2" && args.ns.empty()) {
    fmt::print(stderr,
               "guidefleet worker: --backend ros2 needs --namespace NS (its topics are "
               "/NS/cmd_vel, /NS/mocap/<body>/pose, /NS/estop)\n");
    return 2;
  }
  if (args.backend == "sim" && !args.ns.empty()) {
    fmt::print(stderr, "guidefleet worker: --namespace is for --backend ros2\n");
    return 2;
  }
  if (args.time_scale > 1.0 && args.backend != "sim") {
    fmt::print(stderr, "guidefleet worker: --time-scale is for simulated robots (a scale model)\n");
    return 2;
  }
  core::SetWallTimeScale(args.time_scale);
  CatchStopSignals();
  worker::node::WorkerOptions options;
  options.robot_id = args.robot_id;
  options.lookahead = args.lookahead;
  options.speculate = args.speculate;
  std::unique_ptr<hardware::Ros2Link> link;
  if (args.backend == "ros2") {
    args.ros2.ns = args.ns;
    // Secured, the link speaks with the worker's identity (hardware/ros_access.h).
    args.ros2.dds = args.dds.Options(args.robot_id);
    args.ros2.dds.domain_id = args.ros_domain.value_or(args.dds.domain);
    auto made = hardware::Ros2Link::Create(args.ros2);
    if (!made.ok()) {
      fmt::print(stderr, "guidefleet worker: {}{}\n", made.message(),
                 args.dds.keystore.empty()
                     ? ""
                     : fmt::format(" (were its permissions made with `guidefleet security init {} "
                                   "--ros-robots {}:{}`?)",
                                   args.dds.keystore, args.robot_id, args.ns));
      return 1;
    }
    link = std::move(made).value();
    options.robot = link.get();
  }
  if (core::Status s = args.dds.CheckKeystore(args.robot_id); !s.ok()) {
    fmt::print(stderr, "guidefleet worker: {}\n", s.message());
    return 1;
  }
  auto bus =
      idl::DdsBus::Create(args.dds.Options(args.robot_id), idl::WireRole::kRobot, args.robot_id);
  if (!bus.ok()) {
    fmt::print(stderr, "guidefleet worker: {}\n", bus.message());
    return 1;
  }
  auto node =
      worker::node::WorkerNode::Create(options, std::move(bus).value(), core::SystemClock());
  if (!node.ok()) {
    fmt::print(stderr, "guidefleet worker: {}\n", node.message());
    return 1;
  }
  if (link) {
    spdlog::info("worker {} ready on DDS domain {}: ros2 robot /{} on ROS domain {}", args.robot_id,
                 args.dds.domain, args.ns, args.ros2.dds.domain_id);
  } else {
    spdlog::info("worker {} ready on DDS domain {}", args.robot_id, args.dds.domain);
  }
  (*node)->Run(StopFlag());
  return 0;
}

struct TwinArgs {
  std::string ns;
  std::string scene;
  std::string friction = "1";
  std::string mass = "1";
  DdsArgs dds;
  int64_t parent_pid = 0;
  hardware::TwinOptions options;
};

int RunTwin(TwinArgs args) {
  if (!FollowParent(args.parent_pid)) return 0;
  auto scene = sim::LoadSceneSpec(args.scene);
  if (!scene.ok()) {
    fmt::print(stderr, "guidefleet twin: {}\n", scene.message());
    return 1;
  }
  auto friction = hardware::ParseScaleRange(args.friction);
  auto mass = hardware::ParseScaleRange(args.mass);
  for (const auto* range : {&friction, &mass}) {
    if (!range->ok()) {
      fmt::print(stderr, "guidefleet twin: {}\n", range->message());
      return 2;
    }
  }
  args.options.ns = args.ns;
  const std::string participant = hardware::RobotSideParticipant(args.ns);
  if (core::Status s =
          args.dds.CheckKeystore(participant, "--robots ID --ros-robots ID:" + args.ns);
      !s.ok()) {
    fmt::print(stderr, "guidefleet twin: {}\n", s.message());
    return 1;
  }
  args.options.dds = args.dds.Options(participant);
  args.options.scene = *scene;
  args.options.friction_scale = *friction;
  args.options.mass_scale = *mass;
  CatchStopSignals();
  auto twin = hardware::Twin::Create(args.options);
  if (!twin.ok()) {
    fmt::print(stderr, "guidefleet twin: {}\n", twin.message());
    return 1;
  }
  const hardware::TwinOptions& o = args.options;
  spdlog::info(
      "twin /{} on ROS domain {}: {}, friction x[{}:{}], mass x[{}:{}], pose noise {} m, seed {}, "
      "motion capture {} Hz, watchdog {} ms",
      o.ns, o.dds.domain_id, o.scene.name, o.friction_scale.min, o.friction_scale.max,
      o.mass_scale.min, o.mass_scale.max, o.pose_noise_m, o.seed, o.mocap_rate_hz,
      o.watchdog_s * 1e3);
  (*twin)->Run(StopFlag());
  const hardware::TwinStats s = (*twin)->stats();
  spdlog::info(
      "twin /{} stopped: {} commands, {} watchdog stops, {} emergency stops, {} set-ups, "
      "{} steps breaking a validity rule",
      o.ns, s.commands, s.watchdog_stops, s.estops, s.resets, s.violations);
  return 0;
}

struct EstopArgs {
  std::string ns;
  bool release = false;
  DdsArgs dds;
  double hold_s = 0.0;  // 0: until Ctrl-C
};

// Presses (or releases) the stop on /NS/estop with a latched writer: its state reaches every
// reader now and, for as long as this command runs, every robot link or twin that joins later.
int RunEstop(const EstopArgs& args) {
  CatchStopSignals();
  const std::string participant = hardware::kEstopParticipant;
  if (core::Status s =
          args.dds.CheckKeystore(participant, "--robots ID --ros-robots ID:" + args.ns);
      !s.ok()) {
    fmt::print(stderr, "guidefleet estop: {}\n", s.message());
    return 1;
  }
  auto node = idl::ros2::Node::Create(args.dds.Options(participant));
  if (!node.ok()) {
    fmt::print(stderr, "guidefleet estop: {}\n", node.message());
    return 1;
  }
  const hardware::RobotTopics topics{args.ns};
  auto latched = (*node)->Advertise<idl::ros2::Bool>(topics.estop(), idl::ros2::Qos::kLatched);
  if (!latched.ok()) {
    fmt::print(stderr, "guidefleet estop: {}\n", latched.message());
    return 1;
  }
  if (core::Status s = (*latched)->Publish({!args.release}); !s.ok()) {
    fmt::print(stderr, "guidefleet estop: {}\n", s.message());
    return 1;
  }
  // Readers that are up hear it within moments; say how many did.
  (*latched)->WaitForSubscriptions(1, 2.0);
  const int heard = (*latched)->MatchedSubscriptions();
  fmt::print(stderr, "emergency stop on {} {} ({} readers now)\n", topics.estop(),
             args.release ? "released" : "pressed", heard);
  if (args.release) {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let reliable delivery finish
    return 0;
  }
  fmt::print(stderr,
             "holding it for robots that join later; Ctrl-C ends the hold, robots stay halted "
             "until `guidefleet estop --namespace {} --release`\n",
             args.ns);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(args.hold_s);
  while (!StopFlag() && (args.hold_s <= 0.0 || std::chrono::steady_clock::now() < end)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return 0;
}

}  // namespace

void RegisterRobotCommands(CLI::App& root, int& exit_code) {
  auto w = std::make_shared<WorkerArgs>();
  CLI::App* worker = root.add_subcommand(
      "worker", "One robot worker: joins the DDS domain, takes jobs, runs Guided-RTC");
  worker->add_option("--robot-id", w->robot_id, "This robot's id")->required();
  worker->add_option("--backend", w->backend, "Robot backend: sim, or ros2 (a real robot)")
      ->check(CLI::IsMember({"sim", "ros2"}))
      ->capture_default_str();
  w->dds.Register(*worker, "DDS domain id of the fleet", /*secured=*/true);
  worker->add_flag(
      "--lookahead", w->lookahead,
      "Ask for the next action while planning this one, in every job (docs/planning.md)");
  worker->add_flag("--speculate", w->speculate,
                   "Plan the reach while waiting for an answer, in every job");
  worker
      ->add_option("--parent-pid", w->parent_pid, "Exit when this process (the orchestrator) exits")
      ->group("");
  worker
      ->add_option("--time-scale", w->time_scale,
                   "A scale model's time: the worker's clock runs this many times slower than real "
                   "time (its orchestrator passes it; docs/benchmarks.md, \"A core per robot\")")
      ->check(CLI::Range(1.0, 1000.0))
      ->group("");
  const std::string ros2 = "ros2 backend (docs/hardware.md)";
  worker->add_option("--namespace", w->ns, "The robot's ROS 2 namespace NS: /NS/cmd_vel, ...")
      ->group(ros2);
  worker
      ->add_option("--ros-domain", w->ros_domain,
                   "ROS 2 domain (ROS_DOMAIN_ID) of the robot (default: --domain)")
      ->check(CLI::Range(0, 200))
      ->group(ros2);
  worker
      ->add_option("--mocap-timeout", w->ros2.mocap_timeout_s,
                   "Seconds after which motion capture counts as stale and the robot pauses")
      ->check(kPositive)
      ->capture_default_str()
      ->group(ros2);
  worker->add_option("--command-rate", w->ros2.command_rate_hz, "cmd_vel rate while executing (Hz)")
      ->check(CLI::Range(5.0, 1000.0))
      ->capture_default_str()
      ->group(ros2);
  worker
      ->add_option("--max-speed", w->ros2.max_linear_m_s,
                   "Velocity limit per component (m/s; the angular limit in rad/s follows)")
      ->check(kPositive)
      ->capture_default_str()
      ->group(ros2);
  worker
      ->add_option("--wall-margin", w->ros2.monitor.wall_margin_m,
                   "Stop when the robot comes this close to a shelf wall (m)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str()
      ->group(ros2);
  worker
      ->add_option("--deviation", w->ros2.monitor.deviation_m,
                   "Stop when the end-effector is this far from the plan's path (m)")
      ->check(kPositive)
      ->capture_default_str()
      ->group(ros2);
  worker
      ->add_option("--setup-tolerance", w->ros2.setup_tolerance_m,
                   "How near its start pose each object must be before a job starts (m)")
      ->check(kPositive)
      ->capture_default_str()
      ->group(ros2);
  worker->callback([w, &exit_code] {
    w->ros2.max_angular_rad_s = w->ros2.max_linear_m_s;
    exit_code = RunWorker(*w);
  });

  auto t = std::make_shared<TwinArgs>();
  CLI::App* twin = root.add_subcommand(
      "twin",
      "A hardware twin: a simulated robot and motion capture behind a real robot's ROS 2 topics, "
      "with perturbed physics");
  twin->add_option("--namespace", t->ns, "The robot's ROS 2 namespace NS")->required();
  twin->add_option("--scene", t->scene, "Scene file, or builtin:paper-s1 ... builtin:paper-s10")
      ->required();
  twin->add_option("--friction-scale", t->friction,
                   "Each object's friction is scaled by a factor drawn from A:B")
      ->capture_default_str();
  twin->add_option("--mass-scale", t->mass, "Each object's mass is scaled by a factor from A:B")
      ->capture_default_str();
  twin->add_option("--pose-noise", t->options.pose_noise_m,
                   "Standard deviation of the noise on objects' motion-capture x and y (m)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  twin->add_option("--seed", t->options.seed, "Seed of the perturbation and the noise")
      ->capture_default_str();
  twin->add_option("--mocap-rate", t->options.mocap_rate_hz, "Motion-capture rate (Hz)")
      ->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  twin->add_option("--watchdog", t->options.watchdog_s,
                   "Stop when no cmd_vel came for this long (s)")
      ->check(kPositive)
      ->capture_default_str();
  twin->add_option("--max-speed", t->options.max_linear_m_s,
                   "The robot's own velocity limit per component (m/s, rad/s)")
      ->check(kPositive)
      ->capture_default_str();
  t->dds.Register(*twin, "ROS 2 domain (ROS_DOMAIN_ID)", /*secured=*/true);
  twin->add_option("--parent-pid", t->parent_pid, "Exit when this process exits")->group("");
  twin->callback([t, &exit_code] {
    t->options.max_angular_rad_s = t->options.max_linear_m_s;
    exit_code = RunTwin(*t);
  });

  auto e = std::make_shared<EstopArgs>();
  CLI::App* estop = root.add_subcommand(
      "estop", "Press (and hold, latched) or release a real robot's emergency stop on /NS/estop");
  estop->add_option("--namespace", e->ns, "The robot's ROS 2 namespace NS")->required();
  estop->add_flag("--release", e->release, "Release the stop instead of pressing it");
  estop->add_option("--hold", e->hold_s, "Hold the latch this many seconds (default: until Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  e->dds.Register(*estop, "ROS 2 domain (ROS_DOMAIN_ID)", /*secured=*/true);
  estop->callback([e, &exit_code] { exit_code = RunEstop(*e); });
}

}  // namespace gf::cli

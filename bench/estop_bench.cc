// How fast the emergency stop halts a robot: a hardware twin in this process, driven at 0.05 m/s
// over /b1/cmd_vel, gets a true on /b1/estop; the latency is from publishing the stop to the
// first motion-capture sample that shows the end-effector standing for good (the twin's own
// stamps, 120 Hz; a sample taken up to one tick after the stop). Repeated, released in between.
// Target (issue 7): within 100 ms.
//   build/bench/estop [--presses N]   (default 20; DDS on loopback, domain 201)
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <spdlog/spdlog.h>

#include <core/clock.h>
#include <hardware/twin.h>
#include <sim/builtin_scenes.h>

namespace {

using namespace gf;

struct Sample {
  int64_t stamp_ns;
  double x;
};

void Sleep(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

}  // namespace

int main(int argc, char** argv) {
  int presses = 20;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--presses") == 0) presses = std::max(1, std::atoi(argv[i + 1]));
  }
  spdlog::set_level(spdlog::level::err);  // the twin logs every press
  hardware::TwinOptions o;
  o.ns = "b1";
  o.dds = {201, ""};  // outside the tests' domains (10-199)
  o.scene = *sim::LoadSceneSpec("builtin:paper-s1");
  auto twin = hardware::Twin::Create(o);
  if (!twin.ok()) {
    std::fprintf(stderr, "estop bench: %s\n", twin.message().c_str());
    return 1;
  }
  auto node = idl::ros2::Node::Create(o.dds);
  if (!node.ok()) return 1;
  const hardware::RobotTopics topics{o.ns};
  auto cmd =
      std::move((*node)->Advertise<idl::ros2::Twist>(topics.cmd_vel(), idl::ros2::Qos::kDefault))
          .value();
  auto estop =
      std::move((*node)->Advertise<idl::ros2::Bool>(topics.estop(), idl::ros2::Qos::kDefault))
          .value();
  std::mutex mutex;
  std::vector<Sample> samples;
  (*node)->Subscribe<idl::ros2::PoseStamped>(
      topics.mocap(hardware::kEndEffectorBody), idl::ros2::Qos::kSensorData,
      [&](const idl::ros2::PoseStamped& m) {
        const std::lock_guard<std::mutex> lock(mutex);
        samples.push_back({idl::ros2::UnixNsFromTime(m.stamp), m.position.x});
      });
  std::atomic<bool> stop{false};
  std::thread runner([&] { (*twin)->Run(stop); });
  cmd->WaitForSubscriptions(1, 10.0);
  estop->WaitForSubscriptions(1, 10.0);
  std::atomic<bool> driving{true};
  std::atomic<double> vx{0.05};
  std::thread driver([&] {
    while (driving) {
      cmd->Publish({{vx, 0.0, 0.0}, {}});
      Sleep(0.02);
    }
  });
  std::vector<double> latencies_ms;
  for (int p = 0; p < presses; ++p) {
    vx = p % 2 == 0 ? 0.05 : -0.05;  // back and forth: it stays near the start
    Sleep(0.3);
    const int64_t pressed = core::UnixTimeNs();
    estop->Publish({true});
    Sleep(0.4);
    std::vector<Sample> seen;
    {
      const std::lock_guard<std::mutex> lock(mutex);
      seen.swap(samples);
    }
    // The first sample that shows the robot standing for good: the one after its last move.
    size_t last_move = 0;
    for (size_t k = 1; k < seen.size(); ++k) {
      if (seen[k].x != seen[k - 1].x) last_move = k;
    }
    if (last_move == 0 || last_move + 1 >= seen.size()) {
      std::fprintf(stderr, "press %d: the robot did not move, or never stood still\n", p);
      continue;
    }
    latencies_ms.push_back(static_cast<double>(seen[last_move + 1].stamp_ns - pressed) / 1e6);
    estop->Publish({false});
  }
  driving = false;
  driver.join();
  stop = true;
  runner.join();
  if (latencies_ms.empty()) return 1;
  std::sort(latencies_ms.begin(), latencies_ms.end());
  const auto at = [&](double q) {
    return latencies_ms[std::min(
        latencies_ms.size() - 1,
        static_cast<size_t>(q * static_cast<double>(latencies_ms.size())))];
  };
  std::printf(
      "emergency stop -> robot still (ms), %zu presses at 0.05 m/s, motion capture 120 Hz\n",
      latencies_ms.size());
  std::printf("  median %.1f, p90 %.1f, max %.1f, min %.1f\n", at(0.5), at(0.9),
              latencies_ms.back(), latencies_ms.front());
  std::printf("  target max < 100 ms: %s\n", latencies_ms.back() < 100.0 ? "met" : "NOT met");
  return 0;
}

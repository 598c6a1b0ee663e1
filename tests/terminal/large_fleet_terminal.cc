// large_fleet_terminal: the real terminal server over a FakeFleet of 1000 robots and a queue of
// 300 requests that keeps moving (a request arrives and another is answered every 50 ms; 100
// robots' poses change every 100 ms), for large_fleet_browser_test.py. Prints one JSON line
// ({"url", "operator", "watcher"}) when it is serving, then runs until its stdin closes, or for
// at most --seconds (default 300): it always ends by itself.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <core/clock.h>
#include <terminal/server.h>

#include "fake_fleet.h"

namespace {

using gf::core::RobotState;
using gf::orchestrator::RobotView;

constexpr int kRobots = 1000;
constexpr int kQueued = 300;
constexpr int64_t kMs = 1'000'000;

const char kScene[] = R"({"name": "paper-s1", "shelf": {"x_min": 1.193, "x_max": 1.787,
  "y_min": -0.339, "y_max": 0.245, "wall_thickness": 0.01, "open_side": "x_min"},
  "robot": {"x": 1.268, "y": -0.179, "yaw": -0.07, "hand": "prototype"},
  "objects": [{"name": "o1", "shape": "cylinder", "radius": 0.03, "x": 1.57, "y": -0.03, "goal": false},
              {"name": "o2", "shape": "cylinder", "radius": 0.03, "x": 1.67, "y": 0.16, "goal": false},
              {"name": "g", "shape": "cylinder", "radius": 0.03, "x": 1.72, "y": 0.0, "goal": true}]})";

// r1 ... r1000: r7 and r500 faulted, r3, r4 and r5 lost, 290 waiting (the first whose number
// ends in 0, 1 or 2), the rest planning or executing.
std::vector<RobotView> Fleet(int tick) {
  std::vector<RobotView> robots;
  int waiting = 0;
  for (int k = 1; k <= kRobots; ++k) {
    RobotView v;
    v.worker.robot_id = "r" + std::to_string(k);
    v.worker.backend = "sim";
    v.worker.alive = !(k >= 3 && k <= 5);
    v.worker.job_id = "job-r" + std::to_string(k);
    v.worker.budget_s = 300.0;
    v.worker.used_s = static_cast<double>((k * 7 + tick) % 300);
    const bool waits = k % 10 < 3 && k != 500 && waiting < 290;
    if (waits) ++waiting;
    v.worker.state = waits   ? RobotState::kWaiting
                     : k % 2 ? RobotState::kPlanning
                             : RobotState::kExecuting;
    if (k == 7 || k == 500) {
      v.worker.state = RobotState::kPaused;
      v.worker.fault = "motion capture stale for 2.1 s";
    }
    v.scene_json = kScene;
    if ((k + tick) % 10 == 0) {  // a tenth of the robots have moved
      v.robot_x = 1.268 + 0.001 * (tick % 50);
      v.robot_y = -0.179;
      v.objects_xy = {1.57, -0.03, 1.67, 0.16, 1.72, 0.0};
      v.pose_ns = (1'000 + tick) * 100 * kMs;
    }
    robots.push_back(std::move(v));
  }
  return robots;
}

gf::operator_queue::Request Asking(int n, int64_t now_ns) {
  gf::operator_queue::Request r = gf::terminal::MakeRequest(
      "q" + std::to_string(n), "r" + std::to_string(1 + n % kRobots), now_ns);
  r.observation_json = std::string(R"({"scene": )") + kScene +
                       R"(, "robot": {"x": 1.268, "y": -0.179, "yaw": -0.07},
                       "objects": [{"name": "o1", "x": 1.57, "y": -0.03, "yaw": 0},
                                   {"name": "o2", "x": 1.67, "y": 0.16, "yaw": 0},
                                   {"name": "g", "x": 1.72, "y": 0.0, "yaw": 0}]})";
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 300.0;
  if (argc == 3 && std::string(argv[1]) == "--seconds") seconds = std::atof(argv[2]);
  spdlog::set_level(spdlog::level::warn);  // stdout carries the one line the test reads
  gf::terminal::FakeFleet fleet;
  int64_t now_ns = gf::core::UnixTimeNs();  // the terminal's clock: waiting times read true
  fleet.now_ns = now_ns;
  fleet.SetRobots(Fleet(0));
  int next = 0;
  for (; next < kQueued; ++next)
    fleet.AddRequest(Asking(next, now_ns - (kQueued - next) * 100 * kMs));
  gf::terminal::TerminalOptions options;
  options.port = 0;
  options.tokens = {{"00000000000000000000000000000001", {"operator", true}},
                    {"00000000000000000000000000000002", {"watcher", false}}};
  auto server = gf::terminal::TerminalServer::Start(options, fleet, fleet);
  if (!server.ok()) {
    std::fprintf(stderr, "large_fleet_terminal: %s\n", server.message().c_str());
    return 1;
  }
  std::printf("%s\n", nlohmann::json{{"url", (*server)->url()},
                                     {"operator", "00000000000000000000000000000001"},
                                     {"watcher", "00000000000000000000000000000002"}}
                          .dump()
                          .c_str());
  std::fflush(stdout);
  std::thread stdin_watch([] {
    std::string line;
    while (std::getline(std::cin, line)) {
    }
    std::exit(0);  // the test is done with us
  });
  stdin_watch.detach();
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int oldest = 0;
  for (int tick = 1; std::chrono::steady_clock::now() < end; ++tick) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    now_ns = gf::core::UnixTimeNs();
    fleet.now_ns = now_ns;
    // Answered by someone, in the queue's order; one more arrives.
    gf::orchestrator::OperatorAnswer reach;
    reach.reach = true;
    (void)fleet.Answer("q" + std::to_string(oldest++), "synthetic", reach);
    fleet.AddRequest(Asking(next++, now_ns));
    if (tick % 2 == 0) fleet.SetRobots(Fleet(tick / 2));
  }
  return 0;
}

// ros2-fastdds-relay: a ROS 2 robot's driver and motion-capture node as eProsima Fast DDS sees
// them (relay.h), for the wire-compatibility test (tests/hardware/fastdds/fastdds_peer_test.cc and
// docs/hardware.md). Loopback only. Runs until SIGINT or SIGTERM, or for --seconds, then prints
// what it relayed.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <string>
#include <thread>

#include <fastdds/dds/log/Log.hpp>

#include <CLI/CLI.hpp>

#include "relay.h"

namespace {
std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "A ROS 2 robot behind eProsima Fast DDS: relays a guidefleet worker's topics under /FRONT "
      "to the robot's under /BACK (cmd_vel, setup, estop) and the robot's motion capture back, "
      "on 127.0.0.1 only."};
  gf::fastdds_peer::RelayOptions options;
  double seconds = 0.0;
  app.add_option("--domain", options.domain, "DDS domain (ROS_DOMAIN_ID)")
      ->check(CLI::Range(0, 200));
  app.add_option("--front", options.front, "the namespace the worker drives (--namespace)")
      ->required();
  app.add_option("--back", options.back, "the robot's namespace (the twin's --namespace)")
      ->required();
  app.add_option("--seconds", seconds, "stop after this long (0: at SIGINT or SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);

  // Fast DDS's own errors go to stderr (its warnings include one for every sample that arrives
  // between a reader's creation and its match).
  eprosima::fastdds::dds::Log::SetVerbosity(eprosima::fastdds::dds::Log::Kind::Error);
  std::string error;
  auto relay = gf::fastdds_peer::Relay::Create(options, &error);
  if (!relay) {
    std::fprintf(stderr, "ros2-fastdds-relay: %s\n", error.c_str());
    return 1;
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  std::printf("relaying /%s <-> /%s on domain %u over Fast DDS (participant index %d)\n",
              options.front.c_str(), options.back.c_str(), options.domain,
              relay->participant_index());
  std::fflush(stdout);
  const auto start = std::chrono::steady_clock::now();
  while (!g_stop && (seconds <= 0.0 || std::chrono::steady_clock::now() - start <
                                           std::chrono::duration<double>(seconds))) {
    relay->Poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const gf::fastdds_peer::RelayCounts c = relay->counts();
  std::string bodies;
  for (const std::string& b : c.bodies) bodies += (bodies.empty() ? "" : ",") + b;
  std::printf("relayed: cmd_vel %llu, setup %llu, estop %llu, mocap %llu (bodies: %s)\n",
              static_cast<unsigned long long>(c.cmd_vel), static_cast<unsigned long long>(c.setup),
              static_cast<unsigned long long>(c.estop), static_cast<unsigned long long>(c.mocap),
              bodies.c_str());
  return 0;
}

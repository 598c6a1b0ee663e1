// fleet-load-robots: N robots' traffic on the real wire (Cyclone DDS, loopback), for
// bench/fleet-load. Each robot is its own DDS participant (an idl::DdsBus speaking as robot rK,
// in its own partition, as a worker process would be), or with --per-participant K, K robots
// share one (idl/dds_robot_group.h: each its own writers and partition, the readers shared), and
// replays recorded runs (RunTrace) in
// answer to the jobs an orchestrator assigns; one thread plays every robot's clock. It stops by
// itself after --seconds and prints what the robots did as one JSON line on stdout.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <idl/dds_bus.h>
#include <idl/dds_robot_group.h>

#include "event_loop.h"
#include "load_robot.h"
#include "run_trace.h"

namespace {

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }

nlohmann::json CountersJson(const gf::bench::LoadCounters& c) {
  return {{"jobs", c.jobs.load()},         {"results", c.results.load()},
          {"requests", c.requests.load()}, {"answers", c.answers.load()},
          {"statuses", c.statuses.load()}, {"poses", c.poses.load()},
          {"actions", c.actions.load()},   {"hellos", c.hellos.load()},
          {"cancels", c.cancels.load()},   {"publish_errors", c.publish_errors.load()}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"N robots' traffic on the real wire, replaying recorded runs (bench/fleet-load)"};
  int robots = 10;
  int first = 1;
  unsigned domain = 0;
  std::string traces_path;
  double seconds = 60.0;
  uint64_t seed = 1;
  std::string published_path;
  std::string dds_config;
  int per_participant = 1;
  app.add_option("--robots", robots, "Robots to play")->check(CLI::Range(1, 2000));
  app.add_option("--per-participant", per_participant,
                 "Robots behind each DDS participant (1: each its own, as worker processes are)")
      ->check(CLI::Range(1, 2000));
  app.add_option("--first", first, "Number of the first robot (ids rFIRST, rFIRST+1, ...)")
      ->check(CLI::PositiveNumber);
  app.add_option("--domain", domain, "DDS domain id")->check(CLI::Range(0, 200));
  app.add_option("--traces", traces_path, "Trace file (bench/fleet-load --extract)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--seconds", seconds, "Stop after this long")->check(CLI::Range(1.0, 3600.0));
  app.add_option("--seed", seed, "Seed of the runs each robot draws");
  app.add_option("--dds-config", dds_config,
                 "Cyclone DDS configuration file (default: the built-in loopback one)")
      ->check(CLI::ExistingFile);
  app.add_option("--published", published_path,
                 "Write each request's id and publishing time (Unix ns) here, one a line");
  CLI11_PARSE(app, argc, argv);
  spdlog::set_level(spdlog::level::warn);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);

  auto traces = gf::bench::LoadTraces(traces_path);
  if (!traces.ok()) {
    std::fprintf(stderr, "fleet-load-robots: %s\n", traces.message().c_str());
    return 2;
  }
  gf::bench::LoadCounters counters;
  gf::bench::EventLoop loop;
  std::vector<std::unique_ptr<gf::bench::LoadRobot>> fleet;
  const auto started = std::chrono::steady_clock::now();
  gf::idl::DdsOptions options;
  options.domain_id = domain;
  options.config_file = dds_config;
  for (int group = first; group < first + robots && !g_stop; group += per_participant) {
    std::vector<std::string> ids;
    for (int k = group; k < std::min(group + per_participant, first + robots); ++k)
      ids.push_back("r" + std::to_string(k));
    auto buses = gf::idl::CreateRobotGroup(options, ids);
    if (!buses.ok()) {
      std::fprintf(stderr, "fleet-load-robots: robots %s...: %s\n", ids.front().c_str(),
                   buses.message().c_str());
      return 1;
    }
    for (size_t i = 0; i < ids.size(); ++i) {
      const int k = group + static_cast<int>(i);
      fleet.push_back(std::make_unique<gf::bench::LoadRobot>(
          ids[i], std::move((*buses)[i]), loop, traces.value().runs,
          seed * 1000003ULL + static_cast<uint64_t>(k), counters));
      if (gf::core::Status s = fleet.back()->Start(); !s.ok()) {
        std::fprintf(stderr, "fleet-load-robots: robot %s: %s\n", ids[i].c_str(),
                     s.message().c_str());
        return 1;
      }
      if (fleet.size() % 100 == 0)
        std::fprintf(stderr, "fleet-load-robots: %zu robots up\n", fleet.size());
    }
  }
  const double startup_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::fprintf(stderr, "fleet-load-robots: %zu robots up in %.1f s; playing for %.0f s\n",
               fleet.size(), startup_s, seconds);
  double max_late_s = 0.0;
  for (int tick = 0; tick < static_cast<int>(seconds) && !g_stop; ++tick) {
    std::this_thread::sleep_for(std::chrono::seconds(1));
    max_late_s = std::max(max_late_s, loop.TakeMaxLateS());
    if ((tick + 1) % 10 == 0)
      std::fprintf(stderr, "fleet-load-robots: %d s: %s\n", tick + 1,
                   CountersJson(counters).dump().c_str());
  }
  for (auto& robot : fleet) robot->Stop();
  loop.Quit();
  nlohmann::json out = CountersJson(counters);
  out["robots"] = fleet.size();
  out["per_participant"] = per_participant;
  out["startup_s"] = startup_s;
  out["loop_max_late_s"] = max_late_s;
  out["traces"] = traces.value().source;
  if (!published_path.empty()) {
    FILE* f = std::fopen(published_path.c_str(), "w");
    if (f == nullptr) {
      std::fprintf(stderr, "fleet-load-robots: cannot write %s\n", published_path.c_str());
    } else {
      for (const auto& [id, ns] : counters.published)
        std::fprintf(f, "%s %lld\n", id.c_str(), static_cast<long long>(ns));
      std::fclose(f);
    }
  }
  std::printf("%s\n", out.dump().c_str());
  std::fflush(stdout);
  fleet.clear();
  return 0;
}

// What DDS Security costs the fleet's wire: the orchestrator's bus in this process and a robot's
// in a child process (this program again, with --echo), over loopback, unsecured and secured
// (a keystore made for the run by `guidefleet security init`: authentication, access control, every
// topic encrypted). Per mode: the join - from starting the robot's process to the orchestrator's
// answer writer matching its reader (process start, discovery and, secured, the authentication
// handshake) - and the round trip of an answer to the robot and the action report it sends back,
// one at a time. The modes alternate, twice each, so that both see the same machine.
//   build/bench/wire [--round-trips N]   (default 2000; DDS on loopback, domain 202)
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include <security/keystore.h>
#include <signal.h>
#include <spawn.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <idl/dds_bus.h>
#include <idl/wire_roles.h>

extern char** environ;

namespace {

using namespace gf;
using Clock = std::chrono::steady_clock;

constexpr uint32_t kDomain = 202;  // outside the tests' domains (10-199)

// The robot's side: every answer is echoed back as an action report with its request id.
int Echo(const std::string& keystore) {
  idl::DdsOptions options{kDomain, "", {}};
  if (!keystore.empty()) options.security = security::FilesOf(keystore, "r1");
  auto made = idl::DdsBus::Create(options, idl::WireRole::kRobot, "r1");
  if (!made.ok()) {
    std::fprintf(stderr, "wire bench (robot): %s\n", made.message().c_str());
    return 1;
  }
  idl::Bus& bus = **made;
  bus.Subscribe([&bus](const idl::GuidanceAnswer& a) {
    idl::ActionReport r;
    r.job_id = "bench";
    r.request_id = a.request_id;
    r.action_json = "{}";
    bus.Publish(r);
  });
  if (!bus.Start().ok()) return 1;
  for (;;) pause();
}

struct Figures {
  double join_ms = 0;
  std::vector<double> rtt_us;
};

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())))];
}

bool Measure(const std::string& keystore, int round_trips, Figures& out) {
  idl::DdsOptions options{kDomain, "", {}};
  if (!keystore.empty()) options.security = security::FilesOf(keystore, "orchestrator");
  auto made = idl::DdsBus::Create(options, idl::WireRole::kOrchestrator, "orchestrator");
  if (!made.ok()) {
    std::fprintf(stderr, "wire bench: %s\n", made.message().c_str());
    return false;
  }
  idl::Bus& bus = **made;
  std::mutex mutex;
  std::condition_variable arrived;
  std::string last;
  bus.Subscribe([&](const idl::ActionReport& r) {
    const std::lock_guard<std::mutex> lock(mutex);
    last = r.request_id;
    arrived.notify_all();
  });
  if (!bus.Start().ok()) return false;

  char self[4096] = {};
  if (readlink("/proc/self/exe", self, sizeof self - 1) <= 0) return false;
  std::vector<std::string> args = {self, "--echo"};
  if (!keystore.empty()) args.insert(args.end(), {"--keystore", keystore});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto started = Clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, self, nullptr, nullptr, argv.data(), environ) != 0) return false;
  const bool joined = bus.WaitForReaders(idl::Topic::kGuidanceAnswer, 1, 30.0);
  out.join_ms = std::chrono::duration<double, std::milli>(Clock::now() - started).count();
  auto came_back = [&](const std::string& id, double timeout_s) {
    std::unique_lock<std::mutex> lock(mutex);
    return arrived.wait_for(lock, std::chrono::duration<double>(timeout_s),
                            [&] { return last == id; });
  };
  auto answer = [&](const std::string& id) {
    idl::GuidanceAnswer a;
    a.header.robot_id = "r1";
    a.request_id = id;
    a.reach = true;
    a.operator_id = "bench";
    bus.Publish(a);
  };
  // Warm-up, until the robot's report writer has matched the orchestrator's reader too (bounded).
  bool ok = false;
  for (int tries = 0; joined && !ok && tries < 150; ++tries) {
    answer("warm-up");
    ok = came_back("warm-up", 0.2);
  }
  for (int i = 1; ok && i <= round_trips; ++i) {
    const std::string id = "q" + std::to_string(i);
    const auto sent = Clock::now();
    answer(id);
    ok = came_back(id, 5.0);
    out.rtt_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - sent).count());
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  int round_trips = 2000;
  std::string keystore;
  bool echo = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--echo") == 0) echo = true;
    if (std::strcmp(argv[i], "--keystore") == 0 && i + 1 < argc) keystore = argv[++i];
    if (std::strcmp(argv[i], "--round-trips") == 0 && i + 1 < argc)
      round_trips = std::max(10, std::atoi(argv[++i]));
    if (std::strcmp(argv[i], "--help") == 0) {
      std::printf("usage: wire [--round-trips N]   (default 2000)\n");
      return 0;
    }
  }
  spdlog::set_level(spdlog::level::err);
  if (echo) return Echo(keystore);

  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("gf-wire-bench-" + std::to_string(getpid()));
  const std::string init = std::string(GUIDEFLEET_BINARY) + " security init " + dir.string() +
                           " --robots r1 > /dev/null";
  if (std::system(init.c_str()) != 0) {
    std::fprintf(stderr, "wire bench: %s failed\n", init.c_str());
    return 1;
  }
  std::printf("wire bench: %d round trips per run, answer out and action report back, loopback\n",
              round_trips);
  std::printf("%-10s %4s %9s %10s %10s %10s\n", "mode", "run", "join ms", "rtt p50 us",
              "rtt p90 us", "rtt p99 us");
  std::vector<double> p50[2];
  std::vector<double> joins[2];
  int status = 0;
  for (int run = 1; run <= 2 && status == 0; ++run) {
    for (int secured = 0; secured <= 1; ++secured) {
      Figures f;
      if (!Measure(secured ? dir.string() : "", round_trips, f)) {
        std::fprintf(stderr, "wire bench: the %s run failed\n", secured ? "secured" : "plain");
        status = 1;
        break;
      }
      p50[secured].push_back(Quantile(f.rtt_us, 0.5));
      joins[secured].push_back(f.join_ms);
      std::printf("%-10s %4d %9.0f %10.0f %10.0f %10.0f\n", secured ? "secured" : "plain", run,
                  f.join_ms, Quantile(f.rtt_us, 0.5), Quantile(f.rtt_us, 0.9),
                  Quantile(f.rtt_us, 0.99));
      std::fflush(stdout);
    }
  }
  if (status == 0) {
    auto mean = [](const std::vector<double>& v) {
      double s = 0;
      for (double x : v) s += x;
      return s / static_cast<double>(v.size());
    };
    std::printf("secured / plain: round trip (median) x%.2f, join x%.2f\n",
                mean(p50[1]) / mean(p50[0]), mean(joins[1]) / mean(joins[0]));
  }
  std::filesystem::remove_all(dir);
  return status;
}

// What one request costs the memory of the processes on the wire, once it is over. Requests,
// answers and withdrawals are keyed by request id (docs/wire.md, "Instances"), so every request
// is a DDS instance of its own on both sides; retiring it (Bus::Retire) should give everything
// back. Here the orchestrator's bus and a robot's bus run in this process, on loopback, and go
// through request -> answer -> action report cycles one at a time, retiring as the fleet does (the
// robot its request when the answer arrives, the orchestrator the answer when the report names it).
// Every --every cycles it prints the heap in use (core/heap_usage.h) and the bytes per cycle
// since the first print; a flat heap prints about 0.
//   build/bench/wire-instances [--cycles N] [--every N] [--no-retire] [--withdraw]
//   (default 40000 cycles; DDS on loopback, domain 203. Preload jemalloc for its statistics.)
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>

#include <spdlog/spdlog.h>

#include <core/heap_usage.h>
#include <idl/dds_bus.h>

namespace {

using namespace gf;

constexpr uint32_t kDomain = 203;  // outside the tests' domains (10-199)

struct Options {
  long cycles = 40000;
  long every = 4000;
  bool retire = true;
  bool withdraw = false;  // the robot withdraws each request instead of waiting for its answer
  long fresh_every = 0;   // make both buses again every this many cycles (0: never)
};

bool Parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--cycles" || a == "--every" || a == "--fresh-every") && i + 1 < argc) {
      (a == "--cycles"  ? o.cycles
       : a == "--every" ? o.every
                        : o.fresh_every) = std::atol(argv[++i]);
    } else if (a == "--no-retire") {
      o.retire = false;
    } else if (a == "--withdraw") {
      o.withdraw = true;
    } else {
      return false;
    }
  }
  return o.cycles > 0 && o.every > 0;
}

double InUseMiB() { return static_cast<double>(core::ReadHeapUsage().in_use_bytes) / 1048576.0; }

// The orchestrator's bus and a robot's, subscribed to each other, matched; cycles finished are
// counted in `finished`.
struct Buses {
  std::unique_ptr<idl::Bus> orchestrator, robot;
};

std::mutex mutex;
std::condition_variable done;
long finished = 0;  // cycles over (under mutex)

void Finish() {
  std::lock_guard<std::mutex> lock(mutex);
  ++finished;
  done.notify_all();
}

core::Result<Buses> Connect(const Options& o) {
  const idl::DdsOptions options{kDomain, "", {}};
  auto orchestrator_made =
      idl::DdsBus::Create(options, idl::WireRole::kOrchestrator, "orchestrator");
  if (!orchestrator_made.ok()) return orchestrator_made.status();
  auto robot_made = idl::DdsBus::Create(options, idl::WireRole::kRobot, "r1");
  if (!robot_made.ok()) return robot_made.status();
  Buses b{std::move(*orchestrator_made), std::move(*robot_made)};
  idl::Bus* orchestrator = b.orchestrator.get();
  idl::Bus* robot = b.robot.get();
  orchestrator->Subscribe([&o, orchestrator](const idl::GuidanceRequest& r) {
    if (o.withdraw) return;
    idl::GuidanceAnswer a;
    a.header.robot_id = r.header.robot_id;
    a.request_id = r.request_id;
    a.reach = true;
    a.operator_id = "bench";
    orchestrator->Publish(a);
  });
  orchestrator->Subscribe([&o, orchestrator](const idl::RequestWithdrawal& w) {
    if (o.retire) orchestrator->Retire(w.request_id);
    Finish();
  });
  orchestrator->Subscribe([&o, orchestrator](const idl::ActionReport& report) {
    if (o.retire) orchestrator->Retire(report.request_id);
    Finish();
  });
  robot->Subscribe([&o, robot](const idl::GuidanceAnswer& a) {
    if (o.retire) robot->Retire(a.request_id);
    idl::ActionReport report;
    report.job_id = "bench";
    report.request_id = a.request_id;
    report.action_json = "{}";
    robot->Publish(report);
  });
  if (!orchestrator->Start().ok() || !robot->Start().ok() ||
      !orchestrator->WaitForReaders(idl::Topic::kGuidanceAnswer, 1, 10.0) ||
      !robot->WaitForReaders(idl::Topic::kGuidanceRequest, 1, 10.0)) {
    return core::Status::Error("the two buses did not match within 10 s");
  }
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!Parse(argc, argv, o)) {
    std::fprintf(stderr,
                 "usage: wire-instances [--cycles N] [--every N] [--no-retire] [--withdraw] "
                 "[--fresh-every N]\n");
    return 2;
  }
  spdlog::set_level(spdlog::level::warn);
  auto buses = Connect(o);
  if (!buses.ok()) {
    std::fprintf(stderr, "wire-instances: %s\n", buses.message().c_str());
    return 1;
  }
  std::printf(
      "wire-instances: %ld cycles, %s, %s%s, allocator %s\n", o.cycles,
      o.withdraw ? "each request withdrawn" : "each request answered and acted on",
      o.retire ? "retired as the fleet does" : "never retired",
      o.fresh_every > 0
          ? (", both buses made again every " + std::to_string(o.fresh_every) + " cycles").c_str()
          : "",
      core::ReadHeapUsage().allocator.c_str());
  // An observation the size of a paper scene's (about 1 KB).
  const std::string observation(1024, 'x');
  double first_mib = 0;
  long first_cycle = 0;
  const auto start = std::chrono::steady_clock::now();
  for (long i = 1; i <= o.cycles; ++i) {
    if (o.fresh_every > 0 && i > 1 && (i - 1) % o.fresh_every == 0) {
      *buses = Buses{};
      buses = Connect(o);
      if (!buses.ok()) {
        std::fprintf(stderr, "wire-instances: %s\n", buses.message().c_str());
        return 1;
      }
    }
    idl::Bus& robot = *buses->robot;
    idl::GuidanceRequest r;
    r.request_id = "r1-" + std::to_string(getenv("XP_REUSE") ? i % 16 : i);
    r.job_id = "bench";
    r.observation_json = observation;
    robot.Publish(r);
    if (o.withdraw) {
      idl::RequestWithdrawal w;
      w.request_id = r.request_id;
      w.reason = "bench";
      robot.Publish(w);
      if (o.retire) robot.Retire(r.request_id);
    }
    std::unique_lock<std::mutex> lock(mutex);
    if (!done.wait_for(lock, std::chrono::seconds(10), [&] { return finished >= i; })) {
      std::fprintf(stderr, "wire-instances: cycle %ld did not finish within 10 s\n", i);
      return 1;
    }
    lock.unlock();
    if (i % o.every == 0) {
      const double mib = InUseMiB();
      if (first_cycle == 0) {
        first_mib = mib;
        first_cycle = i;
      }
      const double per_cycle =
          i > first_cycle ? (mib - first_mib) * 1048576.0 / static_cast<double>(i - first_cycle)
                          : 0.0;
      const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::printf(
          "  %7ld cycles  %6.1f s  heap in use %7.2f MiB  %+7.0f B a cycle since %ld; "
          "unretired: orchestrator %zu, robot %zu\n",
          i, s, mib, per_cycle, first_cycle, buses->orchestrator->UnretiredRequests(),
          buses->robot->UnretiredRequests());
      std::fflush(stdout);
    }
  }
  return 0;
}

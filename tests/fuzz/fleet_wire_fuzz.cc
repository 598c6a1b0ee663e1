// libFuzzer: the orchestrator's Fleet (orchestrator/fleet.h) fed any sequence of wire messages -
// announcements, statuses, requests, withdrawals, action reports, results and poses, from robots
// it knows, robots it does not and ids that are not even text, with honest or forged sequence
// numbers and stamps, carrying real JSON documents, real ones with a value replaced, or bytes -
// interleaved with the operators' claims and answers, job assignments, lost workers and the
// passing of time. Over the in-process fake wire (the same message checks as DDS). Nothing may
// crash, throw out of a handler (every bus counts what its handlers threw: it must stay 0) or
// leave the queue inconsistent (every open request belongs to a robot that asked it).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include <fuzzer/FuzzedDataProvider.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <orchestrator/fleet.h>
#include <sim/builtin_scenes.h>
#include <sim/scene_json.h>
#include <worker/guidance/observation_json.h>

#include "../support/fake_bus.h"
#include "../support/manual_clock.h"
#include "../support/queue_views.h"
#include "../support/recording_fleet_log.h"

namespace {

using namespace gf;

std::string Id(FuzzedDataProvider& in) {
  static const char* const kIds[] = {"r1",    "r2", "r3", "orchestrator", "",
                                     "r\xff", "j1", "j2", "r1/j1/1",      "r2/j2/1"};
  if (in.ConsumeBool()) return kIds[in.ConsumeIntegralInRange<size_t>(0, 9)];
  return in.ConsumeRandomLengthString(40);
}

// A JSON document for a message: a real one (`real`), the real one with one of its fields' values
// replaced by what a forger might write, or bytes.
std::string Document(FuzzedDataProvider& in, const std::string& real) {
  static const char* const kValues[] = {"1e300",
                                        "-1",
                                        "2.5",
                                        "\"x\"",
                                        "[]",
                                        "{}",
                                        "null",
                                        "true",
                                        "18446744073709551616",
                                        "[[[[[[[[1]]]]]]]]"};
  switch (in.ConsumeIntegralInRange<int>(0, 2)) {
    case 0:
      return in.ConsumeRandomLengthString(200);
    case 1:
      return real;
    default: {
      nlohmann::json doc = nlohmann::json::parse(real);
      auto it = doc.begin();
      std::advance(it, in.ConsumeIntegralInRange<size_t>(0, doc.size() - 1));
      it.value() = nlohmann::json::parse(kValues[in.ConsumeIntegralInRange<size_t>(0, 9)]);
      return doc.dump();
    }
  }
}

// Publishes `m` from `from` as its bus would, or forges its header: a sequence number far ahead
// (UINT64_MAX, or minutes ahead of the clock, within the filter's lead or beyond), any number, or
// none, and a stamp off the clock.
template <typename T>
void Send(FuzzedDataProvider& in, gf::testing::FakeBus& from, const core::Clock& clock, T m) {
  if (!in.ConsumeBool()) {
    (void)from.Publish(std::move(m));
    return;
  }
  if (m.header.robot_id.empty()) m.header.robot_id = from.sender_id();
  const auto now_us = static_cast<uint64_t>(clock.NowNs() / 1000);
  switch (in.ConsumeIntegralInRange<int>(0, 3)) {
    case 0:
      m.header.seq = UINT64_MAX;
      break;
    case 1:
      m.header.seq = now_us + in.ConsumeIntegralInRange<uint64_t>(0, 20ull * 60 * 1'000'000);
      break;
    case 2:
      m.header.seq = in.ConsumeIntegral<uint64_t>();
      break;
    default:
      m.header.seq = 0;
  }
  m.header.stamp_ns = in.ConsumeBool() ? clock.NowNs() : in.ConsumeIntegral<int64_t>();
  from.Forge(m);
}

double Number(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange<int>(0, 3)) {
    case 0:
      return in.ConsumeFloatingPoint<double>();  // NaN, infinities and all
    case 1:
      return in.ConsumeFloatingPointInRange<double>(-10.0, 10.0);
    default:
      return in.ConsumeFloatingPointInRange<double>(0.0, 400.0);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = [] {
    spdlog::set_level(spdlog::level::off);  // the fleet logs what it refuses: millions of lines
    return true;
  }();
  (void)quiet;
  static const core::Scene kScene = *sim::LoadSceneSpec("builtin:paper-s1");
  static const std::string kSceneJson = sim::WriteSceneJson(kScene);
  static const std::string kObservationJson = [] {
    worker::guidance::Observation obs;
    obs.robot_id = "r1";
    obs.scene = &kScene;
    obs.robot = kScene.robot;
    for (const auto& o : kScene.objects) obs.objects.push_back(o.pose);
    obs.time_left_s = 250.0;
    return worker::guidance::ObservationToJson(obs);
  }();
  static const std::string kActionJson =
      R"({"action": "push", "object": "o2", "x": 1.55, "y": 0.12, "outcome": "succeeded",)"
      R"( "planning_time_s": 4.2, "decision_time_s": 2.8})";
  static const std::string kResultJson =
      R"({"success": true, "planner": "rrt", "planning_time_s": 12.5, "guidance_time_s": 3.0,)"
      R"( "idle_time_s": 1.0, "actions_proposed": 2, "actions_succeeded": 1,)"
      R"( "planning_calls": [{"phase": "reach", "duration_s": 1.2, "status": "exact"}]})";
  FuzzedDataProvider in(data, size);
  gf::testing::ManualClock clock;
  gf::testing::FakeWire wire(clock);
  gf::testing::RecordingFleetLog log;
  std::unique_ptr<gf::testing::FakeBus> own_bus = wire.Join("orchestrator");
  const gf::testing::FakeBus& fleet_bus = *own_bus;
  auto made = orchestrator::Fleet::Create(std::move(own_bus), log, clock);
  if (!made.ok()) std::abort();
  std::unique_ptr<orchestrator::Fleet> fleet = std::move(made).value();
  std::vector<std::unique_ptr<gf::testing::FakeBus>> robots;
  for (const char* id : {"r1", "r2", "intruder"}) {
    robots.push_back(wire.Join(id));
    (void)robots.back()->Start();
  }
  for (int step = 0; step < 200 && in.remaining_bytes() > 0; ++step) {
    gf::testing::FakeBus& from = *robots[in.ConsumeIntegralInRange<size_t>(0, robots.size() - 1)];
    const std::string as = in.ConsumeBool() ? std::string() : Id(in);  // "": the bus's own id
    switch (in.ConsumeIntegralInRange<int>(0, 14)) {
      case 0: {
        idl::WorkerAnnouncement m;
        m.header.robot_id = as;
        m.backend = in.ConsumeRandomLengthString(20);
        Send(in, from, clock, m);
        break;
      }
      case 1: {
        idl::RobotStatus m;
        m.header.robot_id = as;
        m.job_id = Id(in);
        m.state = static_cast<core::RobotState>(in.ConsumeIntegralInRange<int>(0, 7));
        m.phase = in.ConsumeRandomLengthString(20);
        m.used_s = Number(in);
        m.budget_s = Number(in);
        m.fault = in.ConsumeRandomLengthString(40);
        Send(in, from, clock, m);
        break;
      }
      case 2: {
        idl::GuidanceRequest m;
        m.header.robot_id = as;
        m.request_id = Id(in);
        m.job_id = Id(in);
        m.observation_json = Document(in, kObservationJson);
        m.time_left_s = Number(in);
        m.ahead = in.ConsumeBool();
        Send(in, from, clock, m);
        break;
      }
      case 3: {
        idl::RequestWithdrawal m;
        m.header.robot_id = as;
        m.request_id = Id(in);
        m.reason = in.ConsumeRandomLengthString(40);
        Send(in, from, clock, m);
        break;
      }
      case 4: {
        idl::ActionReport m;
        m.header.robot_id = as;
        m.job_id = Id(in);
        m.request_id = Id(in);
        m.action_json = Document(in, kActionJson);
        Send(in, from, clock, m);
        break;
      }
      case 5: {
        idl::JobResult m;
        m.header.robot_id = as;
        m.job_id = Id(in);
        m.result_json = Document(in, kResultJson);
        Send(in, from, clock, m);
        break;
      }
      case 6: {
        idl::PoseSample m;
        m.header.robot_id = as;
        m.job_id = Id(in);
        m.robot_x = Number(in);
        m.robot_y = Number(in);
        m.robot_yaw = Number(in);
        const size_t n = in.ConsumeIntegralInRange<size_t>(0, 12);
        for (size_t i = 0; i < n; ++i) m.objects_xy.push_back(Number(in));
        Send(in, from, clock, m);
        break;
      }
      case 7: {
        orchestrator::JobOrder job;
        job.job_id = Id(in);
        job.scene = kScene;
        job.scene_json = kSceneJson;
        job.settings.time_limit_s = 300.0;
        job.settings.push_time_limit_s = 10.0;
        job.settings.budget_clock =
            in.ConsumeBool() ? core::BudgetClock::kWall : core::BudgetClock::kCpu;
        (void)fleet->Assign(job, Id(in));
        break;
      }
      case 8:
        (void)fleet->Claim(Id(in), Id(in));
        break;
      case 9: {
        orchestrator::OperatorAnswer a;
        a.reach = in.ConsumeBool();
        a.object = in.ConsumeBool() ? "o" + std::to_string(in.ConsumeIntegralInRange(0, 9))
                                    : in.ConsumeRandomLengthString(10);
        a.x = Number(in);
        a.y = Number(in);
        a.basis = in.ConsumeRandomLengthString(12);
        (void)fleet->Answer(Id(in), Id(in), a);
        break;
      }
      case 10:
        (void)fleet->Defer(Id(in), Id(in));
        break;
      case 11:
        (void)fleet->SetPolicy(in.ConsumeRandomLengthString(20));
        break;
      case 12:
        wire.Lose(Id(in));
        break;
      case 13:
        clock.Advance(in.ConsumeFloatingPointInRange<double>(0.0, 600.0));
        (void)fleet->NextRequest("op", 0.0);
        break;
      default:
        (void)fleet->NextEvent(0.0);
        (void)fleet->Robots();
        (void)gf::testing::RecentlyClosed(*fleet);
        break;
    }
  }
  // No handler threw, on the orchestrator's side or the robots'.
  if (fleet_bus.stats().handler_errors != 0) std::abort();
  for (const auto& robot : robots) {
    if (robot->stats().handler_errors != 0) std::abort();
  }
  // Every open request is one a live, announced robot asked for a job it runs.
  for (const auto& r : gf::testing::OpenRequests(*fleet)) {
    bool alive = false;
    for (const auto& w : fleet->Workers()) alive = alive || (w.robot_id == r.robot_id && w.alive);
    if (!alive) std::abort();
  }
  return 0;
}

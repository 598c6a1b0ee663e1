// libFuzzer: the JSON documents that arrive over the wire, each given to what reads it in the
// orchestrator. The input is one document; like the wire's checks (idl/message_checks.h), only
// valid UTF-8 within JsonShapeOk's bounds gets this far. Then:
// - ObservationFromJson: a request's observation, as the synthetic operator reads it;
// - Ledger::MarkDone: a job's result, into a real SQLite ledger (a refusal is fine, a throw or
//   undefined behaviour is not);
// - Snapshot: a request's observation, a job's scene and a robot's last action as the terminal
//   embeds them in what every page is sent, dumped as the pages get it.
// Seeds: real documents (tests/fuzz/seeds/documents: an observation, a result, an action).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <idl/message_checks.h>
#include <orchestrator/experiment.h>
#include <orchestrator/fleet_view.h>
#include <orchestrator/ledger.h>
#include <terminal/json_text.h>
#include <terminal/snapshot.h>
#include <worker/guidance/observation_json.h>

namespace {

using namespace gf;

// A ledger with one running job, in a file of its own removed when the fuzzer exits.
struct LedgerWithAJob {
  std::filesystem::path dir;
  std::unique_ptr<orchestrator::Ledger> ledger;
  std::vector<orchestrator::JobSpec> jobs;

  LedgerWithAJob() {
    dir = std::filesystem::temp_directory_path() /
          ("gf-fuzz-documents-" + std::to_string(static_cast<long>(getpid())));
    std::filesystem::create_directories(dir);
    auto opened = orchestrator::Ledger::Open(dir / "fleet.db");
    if (!opened.ok()) std::abort();
    ledger = std::move(opened).value();
    const orchestrator::Experiment experiment = orchestrator::DefaultExperiment();
    jobs = orchestrator::ExpandJobs(experiment);
    if (!ledger->Begin(experiment, jobs, false).ok()) std::abort();
    jobs[0].attempts = 1;
    if (!ledger->MarkRunning(jobs[0], "r1").ok()) std::abort();
  }
  ~LedgerWithAJob() {
    ledger.reset();
    std::error_code ignored;
    std::filesystem::remove_all(dir, ignored);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool quiet = [] {
    spdlog::set_level(spdlog::level::off);
    return true;
  }();
  (void)quiet;
  static LedgerWithAJob store;
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (!idl::ValidUtf8(text) || !idl::JsonShapeOk(text)) return 0;  // the wire refuses these

  (void)worker::guidance::ObservationFromJson(text);

  (void)store.ledger->MarkDone(store.jobs[0], "r1", text, std::nullopt);

  operator_queue::QueueView queue;
  operator_queue::Request request;
  request.request_id = "r1/j1/1";
  request.robot_id = "r1";
  request.job_id = "j1";
  request.observation_json = text;
  queue.requests.push_back(request);
  orchestrator::RobotPage page;
  orchestrator::RobotView robot;
  robot.worker.robot_id = "r1";
  robot.worker.alive = true;
  robot.worker.job_id = "j1";
  robot.scene_json = text;
  robot.last_action_json = text;
  page.robots.push_back(robot);
  page.matching = 1;
  const orchestrator::RobotQuery query;
  const std::string policy = "fifo";
  const terminal::SnapshotParts parts{queue, &page, query, policy, 0};
  terminal::PageMemory memory;
  (void)terminal::JsonText(terminal::Snapshot(parts, &memory));
  (void)terminal::JsonText(terminal::Snapshot(parts, nullptr));
  return 0;
}

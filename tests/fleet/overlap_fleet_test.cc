// The orchestrator's Fleet and a robot's WorkerNode in one process, over real Cyclone DDS on
// loopback, with real planning: a look-ahead answer that arrives before the robot needs it is used,
// a failed push replaces its look-ahead request, and a reach found while waiting withdraws the
// request with its reason. The operator is the AutomaticOperator with scripted decisions (our own
// seam); planning is iteration-limited, so each run plans the same way every time.
#include <atomic>
#include <memory>
#include <mutex>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <idl/dds_bus.h>
#include <orchestrator/automatic_operator.h>
#include <orchestrator/fleet.h>
#include <sim/scene_json.h>
#include <worker/guidance/observation_json.h>
#include <worker/guidance/remote_guidance.h>
#include <worker/node/worker_node.h>

#include "../worker/worker_scenes.h"
#include "fleet_with_worker.h"

namespace gf {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

class OverlapFleetTest : public ::testing::Test, protected gf::testing::FleetWithWorker {
 protected:
  void SetUp() override { ASSERT_TRUE(StartFleetAndWorker(nullptr)); }

  void TearDown() override {
    operator_.reset();
    StopFleetAndWorker();
  }

  // An operator that answers each request with `script(request, observation)`: at once, or for a
  // look-ahead request after `lookahead_think_s` (it gives up if the request is withdrawn first).
  using Script = std::function<orchestrator::OperatorAnswer(const operator_queue::Request&,
                                                            const worker::guidance::Observation&)>;
  void Answer(Script script, double lookahead_think_s = 0.0) {
    operator_ = std::make_unique<orchestrator::AutomaticOperator>(
        *fleet_, "op",
        [script, lookahead_think_s](
            const operator_queue::Request& r) -> core::Result<orchestrator::AutomaticDecision> {
          auto parsed = worker::guidance::ObservationFromJson(r.observation_json);
          if (!parsed.ok()) return parsed.status();
          const bool ahead = !parsed->observation.expected_after.empty();
          return orchestrator::AutomaticDecision{script(r, parsed->observation),
                                                 ahead ? lookahead_think_s : 0.0};
        },
        0.0);
  }

  // Runs `scene` on r1 and returns its result record.
  nlohmann::json Run(const core::Scene& scene, orchestrator::JobSettings settings) {
    settings.guidance = core::JobGuidance::kOperator;
    settings.budget_clock = core::BudgetClock::kCpu;
    settings.time_limit_s = 120.0;
    if (settings.push_time_limit_s == 0.0) settings.push_time_limit_s = 10.0;
    const orchestrator::JobOrder order{"job-1",  scene, sim::WriteSceneJson(scene),
                                       settings, 2,     2500};
    const core::Status assigned = fleet_->Assign(order, "r1");
    EXPECT_TRUE(assigned.ok()) << assigned.message();
    const core::Stopwatch waited;
    while (waited.wall_s() < 240.0) {
      const std::optional<orchestrator::FleetEvent> e = fleet_->NextEvent(1.0);
      if (!e) continue;
      if (const auto* done = std::get_if<orchestrator::JobFinished>(&*e)) {
        ExpectEveryRequestRetired();
        return nlohmann::json::parse(done->result_json);
      }
    }
    ADD_FAILURE() << "the job did not finish in 240 s";
    return {};
  }

  // Once a job is over, neither side keeps any of its requests, answers or withdrawals in its
  // writers' history (idl/bus.h, Retire): each retires them just after the result (bounded wait).
  void ExpectEveryRequestRetired() {
    const core::Stopwatch waited;
    while ((worker_bus_->UnretiredRequests() != 0 || orchestrator_bus_->UnretiredRequests() != 0) &&
           waited.wall_s() < 5.0)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    EXPECT_EQ(worker_bus_->UnretiredRequests(), 0u);
    EXPECT_EQ(orchestrator_bus_->UnretiredRequests(), 0u);
  }

  static orchestrator::OperatorAnswer PushO1() { return {false, "o1", 1.50, 0.20}; }
  static orchestrator::OperatorAnswer Reach() { return {true, "", 0.0, 0.0}; }

  std::unique_ptr<orchestrator::AutomaticOperator> operator_;
};

TEST_F(OverlapFleetTest, ALookAheadAnswerThatArrivesBeforeTheRobotNeedsItIsUsed) {
  std::mutex mutex;
  std::vector<std::string> shown;  // what each request expected, in order
  Answer([&](const operator_queue::Request&, const worker::guidance::Observation& obs) {
    const std::lock_guard<std::mutex> lock(mutex);
    shown.push_back(obs.expected_after);
    return obs.actions_so_far == 0 ? PushO1() : Reach();
  });
  orchestrator::JobSettings settings;
  settings.lookahead = true;
  const nlohmann::json r = Run(worker::testing::Cylinders({{1.70, 0.0}, {1.50, 0.0}}), settings);
  ASSERT_EQ(r["actions"].size(), 2u) << r.dump(2);
  ASSERT_EQ(r["actions"][0]["outcome"], "succeeded") << r["actions"][0].dump();
  // The reach was the look-ahead's answer, decided while the push was planned.
  const nlohmann::json& reach = r["actions"][1];
  EXPECT_EQ(reach["action"], "reach");
  EXPECT_EQ(reach["request_id"], "r1/job-1/2");
  EXPECT_THAT(reach["note"].get<std::string>(), HasSubstr("(look-ahead)"));
  EXPECT_EQ(r["requests"]["lookaheads_used"], 1);
  EXPECT_EQ(r["overlap"]["lookahead"], true);
  const std::lock_guard<std::mutex> lock(mutex);
  ASSERT_GE(shown.size(), 2u);
  EXPECT_EQ(shown[0], "");
  EXPECT_EQ(shown[1], "push o1 -> (1.500, 0.200) succeeds");
  EXPECT_EQ(log_.Withdrawal("r1/job-1/2"), "(none)");
}

TEST_F(OverlapFleetTest, AFailedPushReplacesItsLookAheadRequestWithOneOnTheRealScene) {
  orchestrator::JobSettings settings;
  settings.lookahead = true;
  settings.push_time_limit_s = 1e-4;  // no approach plan in a tenth of a millisecond
  // The look-ahead (request 2) is asked before the approach fails and is still being thought
  // about when it does: it must be withdrawn, and the robot must ask again on the real scene.
  Answer(
      [&](const operator_queue::Request&, const worker::guidance::Observation& obs) {
        return obs.actions_so_far == 0 ? PushO1() : Reach();
      },
      /*lookahead_think_s=*/60.0);
  const nlohmann::json r = Run(worker::testing::Cylinders({{1.70, 0.0}, {1.50, 0.0}}), settings);
  ASSERT_GE(r["actions"].size(), 2u) << r.dump(2);
  EXPECT_EQ(r["actions"][0]["outcome"], "approach_failed");
  EXPECT_EQ(log_.Withdrawal("r1/job-1/2"),
            "replaced by a request on the real scene: the push of o1 did not succeed "
            "(approach_failed)");
  EXPECT_EQ(r["actions"][1]["request_id"], "r1/job-1/3");
  EXPECT_EQ(r["requests"]["lookaheads_replaced"], 1);
}

TEST_F(OverlapFleetTest, AReachFoundWhileWaitingWithdrawsTheRequestAndTheRobotGoes) {
  // No operator at all: only the speculative reach can end the wait.
  orchestrator::JobSettings settings;
  settings.speculate = true;
  const nlohmann::json r = Run(worker::testing::Cylinders({{1.62, 0.0}}), settings);
  EXPECT_EQ(r["success"], true) << r.dump(2);
  EXPECT_EQ(r["requests"]["solved_while_waiting"], true);
  EXPECT_EQ(r["requests"]["withdrawn_solved"], 1);
  EXPECT_EQ(log_.Withdrawal("r1/job-1/1"), worker::guidance::kSolvedOnItsOwn);
  ASSERT_EQ(r["actions"].size(), 1u);
  EXPECT_EQ(r["actions"][0]["source"], "speculation");
  // Its robot reported the wait as speculating, not as waiting with nothing to do.
  bool speculating = false;
  for (const auto& s : log_.states()) speculating = speculating || s.state == "speculating";
  EXPECT_TRUE(speculating);
}

}  // namespace
}  // namespace gf

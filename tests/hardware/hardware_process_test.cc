// The real-robot path as it runs: `guidefleet twin` standing in for robots, `guidefleet worker
// --backend ros2` driving them, and the orchestrator (`run`, `serve`) with its terminal, as
// separate processes over Cyclone DDS on loopback, recording to SQLite.
#include <chrono>
#include <filesystem>
#include <functional>
#include <regex>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tests/support/process_fixture.h>

#include <analytics/database.h>
#include <idl/ros2.h>
#include <terminal/http_client.h>

namespace gf {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

class HardwareProcessTest : public testing::ProcessFixture {
 protected:
  void SetUp() override {
    ProcessFixture::SetUp();
    db_ = Path("fleet.db");
  }

  json Report() {
    EXPECT_EQ(Run("report", {"report", db_, "--format", "json"}, 60.0), 0) << Output("report.err");
    return json::parse(Output("report.out"));
  }
  static const json* Backend(const json& report, const std::string& backend) {
    for (const json& row : report["backends"]) {
      if (row["backend"] == backend) return &row;
    }
    return nullptr;
  }

  // The terminal's port and access token, from the address `serve` printed (bounded wait).
  bool ReadTerminal() {
    for (int k = 0; k < 200 && port_ == 0; ++k) {
      std::smatch m;
      const std::string err = Output("serve.err");
      if (std::regex_search(err, m,
                            std::regex("operator terminal for [a-z]+(?: \\(watches\\))?: "
                                       "http://127.0.0.1:([0-9]+)/\\?token=([0-9a-f]+)"))) {
        port_ = static_cast<uint16_t>(std::stoi(m[1]));
        token_ = m[2];
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return port_ != 0;
  }
  // The first robot as the terminal's snapshot shows it, until `ok` says yes (bounded).
  json RobotUntil(const std::function<bool(const json&)>& ok, double timeout_s) {
    json robot;
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (Clock::now() < deadline) {
      auto reply = terminal::HttpCall("127.0.0.1", port_, "GET", "/api/snapshot", "", 10.0,
                                      terminal::BearerToken(token_));
      if (reply.ok() && reply->status == 200) {
        const json snapshot = json::parse(reply->body);
        if (!snapshot["robots"].empty()) {
          robot = snapshot["robots"][0];
          if (ok(robot)) return robot;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return robot;
  }

  std::string db_;
  uint16_t port_ = 0;  // ReadTerminal's
  std::string token_;
};

TEST_F(HardwareProcessTest, AMixedFleetRunsSimulatedAndRos2RobotsInOneExperiment) {
  const std::string toml = std::string(GUIDEFLEET_SOURCE_DIR) + "/experiments/hardware-twin.toml";
  ASSERT_EQ(Run("run", {"run", toml, "--db", db_, "--domain", domain(), "--port", "0"}, 400.0), 0)
      << Output("run.err");
  EXPECT_NE((Output("run.out") + Output("run.err")).find("2 of 2 jobs done"), std::string::npos)
      << Output("run.err");

  auto db = analytics::Database::Open(db_);
  ASSERT_TRUE(db.ok()) << db.message();
  auto workers = (*db)->Query("SELECT robot_id, backend FROM workers ORDER BY robot_id");
  ASSERT_TRUE(workers.ok());
  ASSERT_EQ(workers->size(), 2u);
  EXPECT_EQ(analytics::AsText((*workers)[0][1]), "sim");
  EXPECT_EQ(analytics::AsText((*workers)[1][1]), "ros2");
  // The ros2 robot's executions take real time, and its state said so.
  auto executing = (*db)->Query(
      "SELECT SUM(end_ns - start_ns) / 1e9 FROM robot_states WHERE robot_id = 'r2' AND "
      "state = 'executing'");
  ASSERT_TRUE(executing.ok());
  EXPECT_GT(analytics::AsDouble((*executing)[0][0]), 1.0);

  const json report = Report();
  const json* sim = Backend(report, "sim");
  const json* ros2 = Backend(report, "ros2");
  ASSERT_NE(sim, nullptr) << report["backends"].dump();
  ASSERT_NE(ros2, nullptr) << report["backends"].dump();
  EXPECT_EQ((*sim)["success"]["runs"], 1);
  EXPECT_EQ((*ros2)["success"]["runs"], 1);
}

TEST_F(HardwareProcessTest, AStronglyPerturbedTwinFailsInExecutionAndTheReportSaysSoPerBackend) {
  const std::string toml = std::string(GUIDEFLEET_SOURCE_DIR) + "/experiments/reality-gap.toml";
  ASSERT_EQ(Run("run", {"run", toml, "--db", db_, "--domain", domain(), "--port", "0"}, 400.0), 0)
      << Output("run.err");
  const json report = Report();
  const json* ros2 = Backend(report, "ros2");
  ASSERT_NE(ros2, nullptr) << report["backends"].dump();
  // Its actuators cannot follow the plans: the monitor stops the reach off its path.
  EXPECT_EQ((*ros2)["failures"]["execution"], 1) << ros2->dump();
  EXPECT_EQ((*ros2)["execution_failures"]["deviation"], 1) << ros2->dump();
  auto db = analytics::Database::Open(db_);
  ASSERT_TRUE(db.ok());
  auto detail = (*db)->Query(
      "SELECT failure, json_extract(result_json, '$.failure_detail') FROM job_results WHERE "
      "robot_id = 'r2'");
  ASSERT_TRUE(detail.ok());
  ASSERT_EQ(detail->size(), 1u);
  EXPECT_EQ(analytics::AsText((*detail)[0][0]), "execution");
  EXPECT_NE(analytics::AsText((*detail)[0][1]).find("from the plan's path"), std::string::npos);
  // The text report has the table.
  ASSERT_EQ(Run("text", {"report", db_}, 60.0), 0);
  EXPECT_NE(Output("text.out").find("Per robot backend (the paper's real-robot table)"),
            std::string::npos);
}

// Stale motion capture and the emergency stop, as the operator terminal shows them.
TEST_F(HardwareProcessTest, StaleMotionCaptureAndTheEmergencyStopShowInTheTerminal) {
  const std::string scene = std::string(GUIDEFLEET_SOURCE_DIR) + "/scenes/quick/quick-1.json";
  const pid_t twin =
      Start("twin", {"twin", "--namespace", "h1", "--scene", scene, "--domain", domain()});
  Start("worker", {"worker", "--robot-id", "r1", "--backend", "ros2", "--namespace", "h1",
                   "--domain", domain()});
  Start("serve", {"serve", "--robots", "1", "--workers", "external", "--operator", "synthetic",
                  "--db", db_, "--domain", domain(), "--port", "0"});
  ASSERT_TRUE(ReadTerminal()) << Output("serve.err");
  ASSERT_EQ(Run("submit", {"submit", "--db", db_, scene, "--time-limit", "120"}, 30.0), 0);

  json robot =
      RobotUntil([](const json& r) { return !r["job_id"].get<std::string>().empty(); }, 30.0);
  ASSERT_FALSE(robot["job_id"].get<std::string>().empty()) << robot.dump();
  EXPECT_EQ(robot["backend"], "ros2");
  std::this_thread::sleep_for(std::chrono::seconds(2));  // the shelf set up, the job under way

  kill(twin, SIGSTOP);  // the motion-capture system freezes
  robot = RobotUntil(
      [](const json& r) {
        return r["fault"].get<std::string>().find("motion capture stale") != std::string::npos;
      },
      10.0);
  EXPECT_NE(robot["fault"].get<std::string>().find("motion capture stale"), std::string::npos)
      << robot.dump();
  EXPECT_EQ(robot["state"], "paused") << robot.dump();
  kill(twin, SIGCONT);
  robot = RobotUntil([](const json& r) { return r["fault"].get<std::string>().empty(); }, 10.0);
  EXPECT_EQ(robot["fault"], "") << robot.dump();

  // The emergency stop halts the robot and its worker: the job ends, no new one starts.
  auto node = idl::ros2::Node::Create({domain_, ""});
  ASSERT_TRUE(node.ok()) << node.message();
  auto estop = (*node)->Advertise<idl::ros2::Bool>("/h1/estop", idl::ros2::Qos::kDefault);
  ASSERT_TRUE(estop.ok());
  ASSERT_TRUE((*estop)->WaitForSubscriptions(2, 10.0));  // the worker and the twin
  ASSERT_TRUE((*estop)->Publish({true}).ok());
  robot = RobotUntil([](const json& r) { return r["state"] == "halted"; }, 10.0);
  EXPECT_EQ(robot["state"], "halted") << robot.dump();
  EXPECT_EQ(robot["fault"], "emergency stop on /h1/estop") << robot.dump();
  auto db = analytics::Database::Open(db_);
  ASSERT_TRUE(db.ok());
  bool ended = false;
  for (int k = 0; k < 100 && !ended; ++k) {
    auto rows = (*db)->Query(
        "SELECT json_extract(result_json, '$.failure_detail'), result_json FROM job_results");
    ended = rows.ok() && !rows->empty();
    if (ended) {
      EXPECT_NE(analytics::AsText((*rows)[0][0]).find("emergency stop"), std::string::npos)
          << analytics::AsText((*rows)[0][1]);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_TRUE(ended) << "the job did not end on the emergency stop";
  auto faults = (*db)->Query("SELECT detail FROM events WHERE kind = 'robot_fault'");
  ASSERT_TRUE(faults.ok());
  EXPECT_GE(faults->size(), 2u);  // stale motion capture, then the emergency stop
  ASSERT_TRUE((*estop)->Publish({false}).ok());
  robot = RobotUntil([](const json& r) { return r["state"] == "idle"; }, 10.0);
  EXPECT_EQ(robot["state"], "idle") << robot.dump();
  EXPECT_EQ(robot["fault"], "");
}

// The stop is latched: pressed (and held by `guidefleet estop`) before the robot's worker starts,
// the worker starts halted and takes no job; released, it is idle and works.
TEST_F(HardwareProcessTest, AWorkerStartedWhileTheStopIsHeldStartsHalted) {
  const std::string scene = std::string(GUIDEFLEET_SOURCE_DIR) + "/scenes/quick/quick-1.json";
  Start("twin", {"twin", "--namespace", "h1", "--scene", scene, "--domain", domain()});
  Start("estop", {"estop", "--namespace", "h1", "--domain", domain()});
  for (int k = 0; k < 100 && Output("estop.err").find("holding it") == std::string::npos; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_NE(Output("estop.err").find("holding it"), std::string::npos) << Output("estop.err");
  Start("worker", {"worker", "--robot-id", "r1", "--backend", "ros2", "--namespace", "h1",
                   "--domain", domain()});
  Start("serve", {"serve", "--robots", "1", "--workers", "external", "--operator", "synthetic",
                  "--db", db_, "--domain", domain(), "--port", "0"});
  ASSERT_TRUE(ReadTerminal()) << Output("serve.err");
  ASSERT_EQ(Run("submit", {"submit", "--db", db_, scene, "--time-limit", "60"}, 30.0), 0);
  json robot = RobotUntil([](const json& r) { return r["state"] == "halted"; }, 30.0);
  EXPECT_EQ(robot["state"], "halted") << robot.dump();
  EXPECT_EQ(robot["fault"], "emergency stop on /h1/estop") << robot.dump();
  // A job given before the orchestrator heard of the stop (the worker's first statuses can go out
  // before the orchestrator matches it) is taken back at the worker's next halted report.
  std::this_thread::sleep_for(std::chrono::seconds(2));
  robot = RobotUntil([](const json& r) { return r["job_id"] == ""; }, 10.0);
  EXPECT_EQ(robot["job_id"], "") << "a halted robot kept a job: " << robot.dump();
  std::this_thread::sleep_for(std::chrono::seconds(3));
  robot = RobotUntil([](const json&) { return true; }, 5.0);
  EXPECT_EQ(robot["job_id"], "") << "a halted robot was given a job: " << robot.dump();
  ASSERT_EQ(
      Run("estop-release", {"estop", "--namespace", "h1", "--release", "--domain", domain()}, 30.0),
      0)
      << Output("estop-release.err");
  robot = RobotUntil([](const json& r) { return r["state"] != "halted"; }, 15.0);
  EXPECT_NE(robot["state"], "halted") << robot.dump();
  EXPECT_EQ(robot["fault"], "") << robot.dump();
  // Released, it runs the job, which was kept.
  robot = RobotUntil([](const json& r) { return r["job_id"] != ""; }, 15.0);
  EXPECT_NE(robot["job_id"], "") << "the job was lost: " << robot.dump();
}

TEST_F(HardwareProcessTest, BadHardwareOptionsAreRefusedWithTheReason) {
  EXPECT_EQ(Run("a", {"worker", "--robot-id", "r1", "--backend", "ros2"}, 10.0), 2);
  EXPECT_NE(Output("a.err").find("--backend ros2 needs --namespace NS"), std::string::npos);
  EXPECT_EQ(Run("b", {"worker", "--robot-id", "r1", "--namespace", "x"}, 10.0), 2);
  EXPECT_NE(Output("b.err").find("--namespace is for --backend ros2"), std::string::npos);
  EXPECT_EQ(
      Run("c",
          {"twin", "--namespace", "t", "--scene", "builtin:paper-s1", "--friction-scale", "2:1"},
          10.0),
      2);
  EXPECT_NE(Output("c.err").find("'2:1': a scale range A:B needs 0 < A <= B"), std::string::npos)
      << Output("c.err");
  EXPECT_EQ(Run("d", {"twin", "--namespace", "t", "--scene", "nowhere.json"}, 10.0), 1);
  EXPECT_NE(Output("d.err").find("nowhere.json"), std::string::npos) << Output("d.err");
  EXPECT_EQ(Run("e", {"twin", "--namespace", "/t", "--scene", "builtin:paper-s1"}, 10.0), 1);
  EXPECT_NE(Output("e.err").find("without leading or trailing '/'"), std::string::npos);
}

}  // namespace
}  // namespace gf

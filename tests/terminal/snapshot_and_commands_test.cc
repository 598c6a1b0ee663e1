#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <terminal/json_text.h>
#include <terminal/operator_commands.h>
#include <terminal/snapshot.h>

#include "../support/queue_views.h"
#include "fake_fleet.h"

namespace gf::terminal {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;
constexpr int64_t kSecond = 1'000'000'000;

// A snapshot of these requests and robots, as the queue and the fleet would hand them over.
json Snap(const std::vector<operator_queue::Request>& open,
          const std::vector<operator_queue::Request>& closed,
          const std::vector<orchestrator::RobotView>& robots, const std::string& policy,
          int64_t now_ns, PageMemory* memory = nullptr) {
  operator_queue::QueueView queue;
  queue.now_ns = now_ns;
  queue.requests = open;
  queue.closed = closed;
  orchestrator::RobotPage page;
  page.robots = robots;
  page.matching = robots.size();
  const orchestrator::RobotQuery query;
  return Snapshot({queue, &page, query, policy, now_ns}, memory);
}

TEST(SnapshotTest, ListsRequestsInTheGivenOrderWithLiveTimes) {
  operator_queue::Request a = MakeRequest("a", "r1", 10 * kSecond);
  a.deadline_ns = a.created_ns + 100 * kSecond;  // wall budget: runs while waiting
  a.state = operator_queue::RequestState::kClaimed;
  a.operator_id = "web-1";
  operator_queue::Request b = MakeRequest("b", "r2", 12 * kSecond);  // CPU budget
  b.observation_json = "not json";
  operator_queue::Request gone = MakeRequest("c", "r3", 5 * kSecond);
  gone.state = operator_queue::RequestState::kWithdrawn;
  gone.end_reason = "worker lost";
  gone.ended_ns = 20 * kSecond;
  const json s = Snap({b, a}, {gone}, {}, "least-slack", 40 * kSecond);
  ASSERT_EQ(s["closed"].size(), 1u);
  EXPECT_EQ(s["closed"][0]["state"], "withdrawn");
  EXPECT_EQ(s["closed"][0]["reason"], "worker lost");
  EXPECT_DOUBLE_EQ(s["closed"][0]["ended_ms"].get<double>(), 20'000.0);
  ASSERT_EQ(s["requests"].size(), 2u);
  EXPECT_EQ(s["requests"][0]["request_id"], "b");
  EXPECT_TRUE(s["requests"][0]["observation"].is_null());
  EXPECT_DOUBLE_EQ(s["requests"][0]["time_left_s"].get<double>(), 100.0);
  EXPECT_FALSE(s["requests"][0]["budget_runs_while_waiting"].get<bool>());
  const json& r = s["requests"][1];
  EXPECT_EQ(r["state"], "claimed");
  EXPECT_EQ(r["operator"], "web-1");
  EXPECT_DOUBLE_EQ(r["waiting_s"].get<double>(), 30.0);
  EXPECT_DOUBLE_EQ(r["time_left_s"].get<double>(), 70.0);
  EXPECT_EQ(r["observation"]["scene"]["name"], "s");
  EXPECT_EQ(s["policy"], "least-slack");
  EXPECT_EQ(s["policies"].size(), 4u);
  EXPECT_DOUBLE_EQ(s["target_diameter_m"].get<double>(), 0.2);
}

TEST(SnapshotTest, RobotsCarryTheirSceneAndLatestPoses) {
  orchestrator::RobotView v;
  v.worker.robot_id = "r1";
  v.worker.alive = true;
  v.worker.state = core::RobotState::kExecuting;
  v.scene_json = R"({"name": "paper-s1"})";
  v.objects_xy = {1.0, 2.0, 3.0, 4.0};
  v.robot_x = 1.2;
  v.pose_ns = 5 * kSecond;
  v.last_action_json = R"({"object": "o4", "outcome": "succeeded"})";
  orchestrator::RobotView idle;
  idle.worker.robot_id = "r2";
  const json s = Snap({}, {}, {v, idle}, "fifo", 6 * kSecond);
  ASSERT_EQ(s["robots"].size(), 2u);
  const json& r = s["robots"][0];
  EXPECT_EQ(r["scene"]["name"], "paper-s1");
  EXPECT_EQ(r["pose"]["objects"], json::parse("[[1.0, 2.0], [3.0, 4.0]]"));
  EXPECT_DOUBLE_EQ(r["pose"]["robot"]["x"].get<double>(), 1.2);
  EXPECT_EQ(r["last_action"]["outcome"], "succeeded");
  EXPECT_TRUE(s["robots"][1]["pose"].is_null());
  EXPECT_TRUE(s["robots"][1]["scene"].is_null());
}

// Robot r1's tile while it runs job j1 on paper-s1.
orchestrator::RobotView RunningTile() {
  orchestrator::RobotView tile;
  tile.worker.robot_id = "r1";
  tile.worker.alive = true;
  tile.worker.job_id = "j1";
  tile.scene_json = R"({"name": "paper-s1"})";
  return tile;
}

// What is large and unchanging goes to a page once; what its previous frame did not name, again.
TEST(SnapshotTest, APageGetsEachObservationAndSceneOnceWhileItHoldsThem) {
  const operator_queue::Request a = MakeRequest("a", "r1", 1 * kSecond);
  const operator_queue::Request b = MakeRequest("b", "r2", 2 * kSecond);
  orchestrator::RobotView tile = RunningTile();
  PageMemory page;
  json s = Snap({a}, {}, {tile}, "fifo", 3 * kSecond, &page);
  EXPECT_EQ(s["requests"][0]["observation"]["scene"]["name"], "s");
  EXPECT_EQ(s["robots"][0]["scene"]["name"], "paper-s1");
  s = Snap({a, b}, {}, {tile}, "fifo", 4 * kSecond, &page);
  EXPECT_FALSE(s["requests"][0].contains("observation"));  // held: as the page has it
  EXPECT_TRUE(s["requests"][1]["observation"].is_object());
  EXPECT_FALSE(s["robots"][0].contains("scene"));
  tile.worker.job_id = "j2";  // a new job: its scene comes
  s = Snap({b}, {}, {tile}, "fifo", 5 * kSecond, &page);
  EXPECT_EQ(s["robots"][0]["scene"]["name"], "paper-s1");
  s = Snap({a, b}, {}, {tile}, "fifo", 6 * kSecond, &page);  // a was not named by the last one
  EXPECT_TRUE(s["requests"][0]["observation"].is_object());
  EXPECT_FALSE(s["requests"][1].contains("observation"));
  page.Forget();  // a frame did not reach it
  s = Snap({a, b}, {}, {tile}, "fifo", 7 * kSecond, &page);
  EXPECT_TRUE(s["requests"][1]["observation"].is_object());
  EXPECT_EQ(page.size(), 3u);
  // Without memory (GET /api/snapshot) everything is in full.
  s = Snap({a}, {}, {tile}, "fifo", 8 * kSecond);
  EXPECT_TRUE(s["requests"][0]["observation"].is_object());
}

// Between the fleet's frames a snapshot carries the queue alone; the page keeps its tiles and
// their scenes, so the next frame with robots does not send the scenes again.
TEST(SnapshotTest, ASnapshotWithoutTheFleetLeavesItOutAndThePageKeepsItsScenes) {
  const operator_queue::Request a = MakeRequest("a", "r1", 1 * kSecond);
  const orchestrator::RobotView tile = RunningTile();
  PageMemory page;
  json s = Snap({a}, {}, {tile}, "fifo", 2 * kSecond, &page);
  EXPECT_EQ(s["robots"][0]["scene"]["name"], "paper-s1");
  operator_queue::QueueView queue;
  queue.requests = {a};
  const orchestrator::RobotQuery query;
  s = Snapshot({queue, nullptr, query, "fifo", 3 * kSecond}, &page);
  EXPECT_FALSE(s.contains("robots"));
  EXPECT_FALSE(s.contains("fleet"));
  EXPECT_FALSE(s.contains("view"));
  EXPECT_EQ(s["requests"].size(), 1u);
  EXPECT_FALSE(s["requests"][0].contains("observation"));  // still held
  EXPECT_EQ(page.size(), 2u);                              // the observation and the scene
  s = Snap({a}, {}, {tile}, "fifo", 4 * kSecond, &page);
  EXPECT_FALSE(s["robots"][0].contains("scene"));  // kept with the tile
  // Without memory, nothing is left out but the fleet's part itself.
  s = Snapshot({queue, nullptr, query, "fifo", 5 * kSecond}, nullptr);
  EXPECT_FALSE(s.contains("robots"));
  EXPECT_TRUE(s["requests"][0]["observation"].is_object());
}

TEST(SnapshotTest, CarriesTheQueuesCountsArrivalsAndTheFleetsSummary) {
  operator_queue::QueueView queue;
  queue.counts = {.open = 300, .claimable = 250, .claimed = 50, .deferred = 2, .ahead = 7};
  queue.arrived = {"x", "y"};
  orchestrator::RobotPage page;
  page.summary.robots = 1000;
  page.summary.lost = 3;
  page.summary.faulted = 2;
  page.summary.waiting = 290;
  page.summary.by_state = {{core::RobotState::kPlanning, 600}, {core::RobotState::kWaiting, 290}};
  page.matching = 290;
  page.first = 24;
  orchestrator::RobotQuery query;
  query.show = orchestrator::RobotShow::kWaiting;
  query.first = 24;
  const json s = Snapshot({queue, &page, query, "fifo", 0}, nullptr);
  EXPECT_EQ(s["queue"]["open"], 300);
  EXPECT_EQ(s["queue"]["claimed"], 50);
  EXPECT_EQ(s["arrived"], json::parse(R"(["x", "y"])"));
  EXPECT_EQ(s["fleet"]["robots"], 1000);
  EXPECT_EQ(s["fleet"]["by_state"]["planning"], 600);
  EXPECT_EQ(s["view"]["show"], "waiting");
  EXPECT_EQ(s["view"]["matching"], 290);
  EXPECT_EQ(s["view"]["first"], 24);
}

class CommandsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fleet.AddRequest(MakeRequest("a", "r1", 1));
    fleet.AddRequest(MakeRequest("b", "r2", 2));
  }
  json Run(const std::string& op, const std::string& text) { return RunCommand(fleet, op, text); }
  FakeFleet fleet;
};

TEST_F(CommandsTest, MalformedCommandsAreRefusedWithTheReason) {
  auto error = [&](const std::string& text) {
    const json reply = Run("op", text);
    EXPECT_FALSE(reply["ok"].get<bool>()) << text;
    return reply.value("error", std::string());
  };
  EXPECT_THAT(error("{nope"), HasSubstr("must be a JSON object"));
  EXPECT_THAT(error("[1]"), HasSubstr("must be a JSON object"));
  EXPECT_THAT(error(R"({"request_id": "a"})"), HasSubstr("needs \"op\""));
  EXPECT_THAT(error(R"({"op": "fly", "request_id": "a"})"), HasSubstr("unknown command \"fly\""));
  EXPECT_THAT(error(R"({"op": "claim"})"), HasSubstr("\"request_id\" must be"));
  EXPECT_THAT(error(R"({"op": "answer", "request_id": "a", "object": "o1", "x": 1})"),
              HasSubstr("\"y\" must be a number"));
  EXPECT_THAT(error(R"({"op": "answer", "request_id": "a", "x": 1, "y": 2})"),
              HasSubstr("a push needs \"object\""));
  EXPECT_THAT(error(R"({"op": "answer", "request_id": "a", "reach": "yes"})"),
              HasSubstr("\"reach\" must be true or false"));
  EXPECT_THAT(error(R"({"op": "drawn", "request_ids": "a"})"), HasSubstr("must be an array"));
  EXPECT_TRUE(fleet.answers().empty());
}

// The attacks of issue 13 on the command protocol: a 200 KB command of nested arrays in "seq"
// (it overflowed the stack when copied and dumped), an oversized one, a seq not worth echoing.
TEST_F(CommandsTest, HostileCommandsAreRefusedWithoutHarm) {
  auto nested = [](int levels) {
    return R"({"op": "claim", "request_id": "a", "seq": )" + std::string(levels, '[') +
           std::string(levels, ']') + "}";
  };
  json reply = Run("op", nested(100'000));  // 200 KB
  EXPECT_FALSE(reply["ok"].get<bool>());
  EXPECT_THAT(reply.value("error", ""), HasSubstr("at most 65536 bytes"));
  reply = Run("op", nested(30'000));  // 60 KB: within the size, far too deep
  EXPECT_FALSE(reply["ok"].get<bool>());
  EXPECT_THAT(reply.value("error", ""), HasSubstr("at most 8 levels"));
  reply = Run("op", R"({"op": "claim", "request_id": "a", "seq": [[[[[[[[[1]]]]]]]]]})");
  EXPECT_THAT(reply.value("error", ""), HasSubstr("at most 8 levels"));
  // Brackets inside strings are text, not nesting.
  reply = Run("op", R"({"op": "claim", "request_id": "[[[[[[[[[[a]]]]]]]]]]", "seq": 1})");
  EXPECT_THAT(reply.value("error", ""), Not(HasSubstr("levels")));
  const std::string huge =
      R"({"op": "claim", "request_id": ")" + std::string(70'000, 'a') + R"("})";
  EXPECT_THAT(Run("op", huge).value("error", ""), HasSubstr("at most 65536 bytes"));
  reply = Run("op", R"({"op": "claim", "request_id": "a", "seq": {"big": [1, 2, 3]}})");
  EXPECT_TRUE(reply["ok"].get<bool>()) << reply.dump();
  EXPECT_FALSE(reply.contains("seq"));  // only numbers and short strings are echoed
  EXPECT_TRUE(fleet.answers().empty());
}

TEST(JsonTextTest, InvalidUtf8BecomesReplacementCharactersInsteadOfAnException) {
  const json doc = {{"robot_id", "r\xff"}, {"ok", true}};
  EXPECT_THROW((void)doc.dump(), json::exception);
  EXPECT_EQ(JsonText(doc), "{\"ok\":true,\"robot_id\":\"r\xef\xbf\xbd\"}");
}

TEST_F(CommandsTest, RepliesEchoTheSequenceNumber) {
  const json reply = Run("op", R"({"op": "claim", "request_id": "a", "seq": 42})");
  EXPECT_TRUE(reply["ok"].get<bool>()) << reply.dump();
  EXPECT_EQ(reply["seq"], 42);
  EXPECT_EQ(reply["op"], "claim");
  EXPECT_EQ(reply["request_id"], "a");
}

TEST_F(CommandsTest, AnswersReachTheClientAndAreRefusedForAnotherOperatorsRequest) {
  ASSERT_TRUE(Run("web-1", R"({"op": "claim", "request_id": "a"})")["ok"].get<bool>());
  const json theirs = Run("web-2", R"({"op": "answer", "request_id": "a", "reach": true})");
  EXPECT_FALSE(theirs["ok"].get<bool>());
  EXPECT_THAT(theirs["error"].get<std::string>(), HasSubstr("being answered by web-1"));
  const json push =
      Run("web-2", R"({"op": "answer", "request_id": "b", "object": "o4", "x": 1.5, "y": 0.1})");
  EXPECT_TRUE(push["ok"].get<bool>()) << push.dump();
  ASSERT_EQ(fleet.answers().size(), 1u);
  EXPECT_EQ(fleet.answers()[0].object, "o4");
  EXPECT_DOUBLE_EQ(fleet.answers()[0].x, 1.5);
  EXPECT_DOUBLE_EQ(fleet.answers()[0].y, 0.1);
  EXPECT_FALSE(fleet.answers()[0].reach);
  const json invalid =
      Run("web-1", R"({"op": "answer", "request_id": "a", "object": "goal", "x": 1, "y": 0})");
  EXPECT_THAT(invalid["error"].get<std::string>(), HasSubstr("is the goal"));
}

TEST_F(CommandsTest, LaterDrawnAndPolicyGoThroughTheClient) {
  EXPECT_TRUE(Run("web-1", R"({"op": "later", "request_id": "a"})")["ok"].get<bool>());
  EXPECT_EQ(gf::testing::OpenRequests(fleet).front().request_id, "b");
  EXPECT_TRUE(Run("web-1", R"({"op": "drawn", "request_ids": ["a", "b", 3]})")["ok"].get<bool>());
  EXPECT_EQ(fleet.drawn(), (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(Run("web-1", R"({"op": "policy", "name": "robot-rr"})")["ok"].get<bool>());
  EXPECT_EQ(fleet.policy(), "robot-rr");
  EXPECT_THAT(Run("web-1", R"({"op": "policy", "name": "lifo"})")["error"].get<std::string>(),
              HasSubstr("unknown queue policy 'lifo'"));
}

}  // namespace
}  // namespace gf::terminal

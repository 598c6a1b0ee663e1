#include <optional>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <terminal/http_client.h>
#include <terminal/server.h>

#include "../support/queue_views.h"
#include "bounded_websocket.h"
#include "fake_fleet.h"

namespace gf::terminal {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

constexpr char kAlice[] = "0123456789abcdef0123456789abcdef";

// A server on 127.0.0.1 (or `bind`) whose one token, kAlice, names operator alice.
TerminalOptions OnPort(uint16_t port, const std::string& bind = "127.0.0.1") {
  TerminalOptions o;
  o.bind = bind;
  o.port = port;
  o.tokens = {{kAlice, {"alice", true}}};
  return o;
}

const HttpHeaders kAsAlice = BearerToken(kAlice);
const std::vector<std::pair<std::string, std::string>> kAliceUpgrade = {
    {"Authorization", std::string("Bearer ") + kAlice}};

class TerminalServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fleet.AddRequest(MakeRequest("a", "r1", 1));
    TerminalOptions options = OnPort(0);
    options.reports = [this](const std::string& format) -> core::Result<std::string> {
      if (fail_reports) return core::Status::Error("the database is busy");
      return "report as " + format;
    };
    auto started = TerminalServer::Start(options, fleet, fleet);
    ASSERT_TRUE(started.ok()) << started.message();
    server = std::move(started).value();
  }
  HttpReply Get(const std::string& target) {
    auto r = HttpCall("127.0.0.1", server->port(), "GET", target, "", 10.0, kAsAlice);
    EXPECT_TRUE(r.ok()) << r.message();
    return r.ok() ? *r : HttpReply{};
  }
  FakeFleet fleet;
  bool fail_reports = false;
  std::unique_ptr<TerminalServer> server;
};

TEST_F(TerminalServerTest, ServesThePageItsAssetsAndTheSnapshot) {
  EXPECT_NE(server->port(), 0);
  EXPECT_EQ(server->url(), "http://127.0.0.1:" + std::to_string(server->port()) + "/");
  const HttpReply page = Get("/");
  EXPECT_EQ(page.status, 200);
  EXPECT_THAT(page.body, HasSubstr("<script src=\"/terminal.js\">"));
  EXPECT_THAT(Get("/terminal.js").body, HasSubstr("new WebSocket"));
  EXPECT_THAT(Get("/terminal.css").body, HasSubstr("#queue"));
  const json snapshot = json::parse(Get("/api/snapshot").body);
  ASSERT_EQ(snapshot["requests"].size(), 1u);
  EXPECT_EQ(snapshot["requests"][0]["request_id"], "a");
  const HttpReply missing = Get("/nothing-here");
  EXPECT_EQ(missing.status, 404);
  EXPECT_THAT(missing.body, HasSubstr("no such page: /nothing-here"));
}

TEST_F(TerminalServerTest, ServesTheReportsOrSaysWhyNot) {
  EXPECT_EQ(Get("/reports").body, "report as html");
  EXPECT_EQ(Get("/reports.json").body, "report as json");
  fail_reports = true;
  const HttpReply busy = Get("/reports");
  EXPECT_EQ(busy.status, 503);
  EXPECT_THAT(busy.body, HasSubstr("the database is busy"));
  auto bare = TerminalServer::Start(OnPort(0), fleet, fleet);
  ASSERT_TRUE(bare.ok());
  auto none = HttpCall("127.0.0.1", (*bare)->port(), "GET", "/reports", "", 10.0, kAsAlice);
  ASSERT_TRUE(none.ok());
  EXPECT_EQ(none->status, 404);
}

TEST_F(TerminalServerTest, CommandsOverHttpAnswerOrSayWhyNot) {
  auto refused =
      HttpCall("127.0.0.1", server->port(), "POST", "/api/command",
               R"({"op": "answer", "request_id": "zzz", "reach": true})", 10.0, kAsAlice);
  ASSERT_TRUE(refused.ok()) << refused.message();
  EXPECT_EQ(refused->status, 409);
  EXPECT_THAT(refused->body, HasSubstr("no request zzz"));
  auto answered = HttpCall("127.0.0.1", server->port(), "POST", "/api/command?operator=mallory",
                           R"({"op": "answer", "request_id": "a", "reach": true})", 10.0, kAsAlice);
  ASSERT_TRUE(answered.ok());
  EXPECT_EQ(answered->status, 200) << answered->body;
  ASSERT_EQ(fleet.answers().size(), 1u);
  EXPECT_TRUE(fleet.answers()[0].reach);
  // The token names the operator; a name in the address counts for nothing.
  EXPECT_EQ(fleet.answered_by(), std::vector<std::string>{"alice"});
}

TEST_F(TerminalServerTest, APortInUseIsAClearError) {
  auto second = TerminalServer::Start(OnPort(server->port()), fleet, fleet);
  ASSERT_FALSE(second.ok());
  EXPECT_THAT(second.message(), HasSubstr("cannot listen on 127.0.0.1:"));
  auto bad = TerminalServer::Start(OnPort(0, "localhost-ish"), fleet, fleet);
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(bad.message(), HasSubstr("is not an IP address"));
}

TEST_F(TerminalServerTest, NobodyListeningIsAClearErrorForTheClient) {
  const uint16_t port = server->port();
  server.reset();
  auto r = HttpCall("127.0.0.1", port, "GET", "/api/snapshot");
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.message(), HasSubstr("cannot reach the orchestrator's terminal at 127.0.0.1:"));
}

// A page's WebSocket: hello, the snapshot, a new snapshot when the queue changes, replies to
// commands.
TEST_F(TerminalServerTest, PagesGetSnapshotsPushedAndRepliesToCommands) {
  BoundedWebSocket ws;
  ASSERT_TRUE(ws.Connect(server->port(), "/ws?operator=mallory", 10.0, kAliceUpgrade));
  // Reads until a message satisfies `want`, at most 50 messages and 10 s each.
  auto read_until = [&](auto want) -> std::optional<json> {
    for (int i = 0; i < 50; ++i) {
      const auto message = ws.Read();
      if (!message) return std::nullopt;
      if (want(*message)) return message;
    }
    return std::nullopt;
  };
  const auto hello = ws.Read();
  ASSERT_TRUE(hello.has_value());
  EXPECT_EQ((*hello)["type"], "hello");
  EXPECT_EQ((*hello)["operator"], "alice");
  const auto first = ws.Read();
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ((*first)["type"], "snapshot");
  EXPECT_EQ((*first)["requests"].size(), 1u);

  fleet.AddRequest(MakeRequest("b", "r2", 2));
  const auto next = read_until(
      [](const json& m) { return m["type"] == "snapshot" && m["requests"].size() >= 2; });
  ASSERT_TRUE(next.has_value()) << "the new request was never pushed";
  EXPECT_EQ((*next)["requests"][1]["request_id"], "b");

  ASSERT_TRUE(ws.Write(R"({"op": "claim", "request_id": "b", "seq": 7})"));
  const auto reply = read_until([](const json& m) { return m["type"] == "result"; });
  ASSERT_TRUE(reply.has_value()) << "no reply to the claim";
  EXPECT_TRUE((*reply)["ok"].get<bool>()) << reply->dump();
  EXPECT_EQ((*reply)["seq"], 7);
  const auto open = gf::testing::OpenRequests(fleet);
  ASSERT_EQ(open.size(), 2u);
  EXPECT_EQ(open[1].operator_id, "alice");
  ws.Close();
}

// The queue's frames go without the robots; the robots go when the fleet changes, at the fleet's
// rate, even while the queue keeps changing.
TEST_F(TerminalServerTest, AQueueChangeAloneSendsTheQueueAndAFleetChangeSendsTheRobots) {
  orchestrator::RobotView robot;
  robot.worker.robot_id = "r1";
  robot.worker.alive = true;
  fleet.SetRobots({robot});
  BoundedWebSocket ws;
  ASSERT_TRUE(ws.Connect(server->port(), "/ws", 10.0, kAliceUpgrade));
  ASSERT_TRUE(ws.Read().has_value());  // hello
  const auto first = ws.Read();
  ASSERT_TRUE(first.has_value());
  ASSERT_EQ((*first)["robots"].size(), 1u) << "a page's first frame carries its robots";
  // The queue alone changes: a frame with the new request and without the robots.
  fleet.AddRequest(MakeRequest("b", "r2", 2));
  std::optional<json> queued;
  for (int i = 0; i < 20 && !queued; ++i) {
    const auto m = ws.Read(5.0);
    if (!m) break;
    if ((*m)["type"] == "snapshot" && (*m)["requests"].size() == 2) queued = m;
  }
  ASSERT_TRUE(queued.has_value()) << "the new request was never pushed";
  EXPECT_FALSE(queued->contains("robots"));
  EXPECT_FALSE(queued->contains("fleet"));
  // The fleet changes while requests keep coming: the robots still go.
  robot.worker.actions = 3;
  fleet.SetRobots({robot});
  bool robots_came = false;
  for (int i = 0; i < 40 && !robots_came; ++i) {
    fleet.AddRequest(MakeRequest("c" + std::to_string(i), "r3", 3 + i));
    const auto m = ws.Read(5.0);
    if (!m) break;
    robots_came =
        m->contains("robots") && (*m)["robots"].size() == 1 && (*m)["robots"][0]["actions"] == 3;
  }
  EXPECT_TRUE(robots_came) << "the fleet's change never reached the page";
  ws.Close();
}

// The race behind an old intermittent hang: a change made after a page's first snapshot but
// before the broadcaster thread first ran was never pushed. A server started and connected to at
// once, with the change made at once, must still push it; repeated to give the race its chances.
TEST_F(TerminalServerTest, AChangeRightAfterThePageConnectsIsPushed) {
  for (int round = 0; round < 20; ++round) {
    FakeFleet fresh;
    fresh.AddRequest(MakeRequest("a", "r1", 1));
    auto started = TerminalServer::Start(OnPort(0), fresh, fresh);
    ASSERT_TRUE(started.ok()) << started.message();
    BoundedWebSocket ws;
    ASSERT_TRUE(ws.Connect((*started)->port(), "/ws", 10.0, kAliceUpgrade));
    ASSERT_TRUE(ws.Read().has_value());  // hello
    ASSERT_TRUE(ws.Read().has_value());  // the first snapshot
    fresh.AddRequest(MakeRequest("b", "r2", 2));
    bool pushed = false;
    for (int i = 0; i < 20 && !pushed; ++i) {
      const auto m = ws.Read(5.0);
      if (!m) break;
      pushed = (*m)["type"] == "snapshot" && (*m)["requests"].size() == 2;
    }
    EXPECT_TRUE(pushed) << "round " << round;
    ws.Close();
  }
}

}  // namespace
}  // namespace gf::terminal

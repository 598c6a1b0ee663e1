// The terminal against hostile clients over real sockets on 127.0.0.1: each attack from the
// security review is refused with a reason and counted, nothing it asked is carried out, and a
// client with the token is still served afterwards.
#include <chrono>
#include <thread>
#include <utility>  // before Boost.Asio 1.74, whose awaitable.hpp uses std::exchange unincluded
#include <vector>

#include <boost/asio.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <terminal/http_client.h>
#include <terminal/operator_commands.h>
#include <terminal/server.h>

#include "bounded_websocket.h"
#include "fake_fleet.h"

namespace gf::terminal {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

constexpr char kAlice[] = "0123456789abcdef0123456789abcdef";
constexpr char kWatcher[] = "fedcba9876543210fedcba9876543210";

class HostileClientTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fleet.AddRequest(MakeRequest("a", "r1", 1));
    TerminalOptions o;
    o.port = 0;
    o.tokens = {{kAlice, {"alice", true}}, {kWatcher, {"watcher", false}}};
    o.max_connections = 8;
    auto started = TerminalServer::Start(o, fleet, fleet);
    ASSERT_TRUE(started.ok()) << started.message();
    server = std::move(started).value();
  }
  HttpReply Call(const std::string& method, const std::string& target, const std::string& body,
                 const HttpHeaders& headers) {
    auto r = HttpCall("127.0.0.1", server->port(), method, target, body, 10.0, headers);
    EXPECT_TRUE(r.ok()) << r.message();
    return r.ok() ? *r : HttpReply{};
  }
  HttpHeaders Alice(HttpHeaders more = {}) {
    HttpHeaders h = BearerToken(kAlice);
    h.insert(h.end(), more.begin(), more.end());
    return h;
  }
  uint64_t Refused(const std::string& kind) {
    const auto all = server->refusals();
    const auto it = all.find(kind);
    return it == all.end() ? 0 : it->second;
  }
  // Whether an honest client is still served.
  void ExpectStillServed() {
    const HttpReply r = Call("GET", "/api/snapshot", "", Alice());
    EXPECT_EQ(r.status, 200) << r.body;
  }

  FakeFleet fleet;
  std::unique_ptr<TerminalServer> server;
};

const std::string kPolicy = R"({"op": "policy", "name": "least-slack"})";

TEST_F(HostileClientTest, NoTokenOrAWrongOneGetsNothing) {
  for (const char* target : {"/", "/terminal.js", "/api/snapshot", "/reports"}) {
    const HttpReply r = Call("GET", target, "", {});
    EXPECT_EQ(r.status, 401) << target;
    EXPECT_THAT(r.body, HasSubstr("access token")) << target;
    EXPECT_THAT(r.body, ::testing::Not(HasSubstr("request_id")));
  }
  const HttpReply forged = Call("POST", "/api/command?operator=alice", kPolicy,
                                BearerToken("0123456789abcdef0123456789abcdee"));
  EXPECT_EQ(forged.status, 401);
  EXPECT_EQ(fleet.policy(), "fifo");
  BoundedWebSocket ws;
  EXPECT_FALSE(ws.Connect(server->port(), "/ws?operator=alice", 5.0));
  EXPECT_GE(Refused("token"), 6u);
  ExpectStillServed();
}

TEST_F(HostileClientTest, AForeignHostOrOriginIsRefusedEvenWithTheToken) {
  // DNS rebinding: the page's own name in Host.
  const HttpReply rebound =
      Call("GET", "/api/snapshot", "", Alice({{"Host", "attacker.example:80"}}));
  EXPECT_EQ(rebound.status, 403);
  EXPECT_THAT(rebound.body, HasSubstr("attacker.example"));
  // A cross-site command, as a page on evil.example would send it.
  const HttpReply cross =
      Call("POST", "/api/command", kPolicy, Alice({{"Origin", "https://evil.example"}}));
  EXPECT_EQ(cross.status, 403);
  // text/plain: what a page may send cross-site without asking first.
  const HttpReply plain =
      Call("POST", "/api/command", kPolicy, Alice({{"Content-Type", "text/plain"}}));
  EXPECT_EQ(plain.status, 415);
  EXPECT_EQ(fleet.policy(), "fifo");
  BoundedWebSocket ws;
  EXPECT_FALSE(ws.Connect(
      server->port(), "/ws", 5.0,
      {{"Authorization", std::string("Bearer ") + kAlice}, {"Origin", "https://evil.example"}}));
  EXPECT_GE(Refused("host"), 1u);
  EXPECT_GE(Refused("origin"), 2u);
  EXPECT_GE(Refused("content_type"), 1u);
  // The page's own origin is welcome.
  BoundedWebSocket own;
  ASSERT_TRUE(own.Connect(server->port(), "/ws", 5.0,
                          {{"Authorization", std::string("Bearer ") + kAlice},
                           {"Origin", "http://127.0.0.1:" + std::to_string(server->port())}}));
  const auto hello = own.Read();
  ASSERT_TRUE(hello.has_value());
  EXPECT_EQ((*hello)["operator"], "alice");
  own.Close();
}

TEST_F(HostileClientTest, AWatchingTokenCannotAnswer) {
  const HttpReply r =
      Call("POST", "/api/command", R"({"op": "answer", "request_id": "a", "reach": true})",
           BearerToken(kWatcher));
  EXPECT_EQ(r.status, 409);
  EXPECT_THAT(r.body, HasSubstr("only watches"));
  EXPECT_TRUE(fleet.answers().empty());
  BoundedWebSocket ws;
  ASSERT_TRUE(ws.Connect(server->port(), "/ws", 5.0,
                         {{"Authorization", std::string("Bearer ") + kWatcher}}));
  const auto hello = ws.Read();
  ASSERT_TRUE(hello.has_value());
  EXPECT_EQ((*hello)["operator"], "watcher");
  EXPECT_TRUE((*hello)["watch"].get<bool>());
  ws.Close();
}

TEST_F(HostileClientTest, OversizedAndDeeplyNestedCommandsAreRefused) {
  // 200 KB of nested arrays: once a crash (stack overflow in the copy and dump).
  const std::string deep =
      R"({"op":"claim","seq":)" + std::string(100000, '[') + std::string(100000, ']') + "}";
  const HttpReply big = Call("POST", "/api/command", deep, Alice());
  EXPECT_EQ(big.status, 413);
  const std::string nested = R"({"op":"claim","request_id":"a","seq":)" + std::string(20, '[') +
                             std::string(20, ']') + "}";
  const HttpReply deep_small = Call("POST", "/api/command", nested, Alice());
  EXPECT_EQ(deep_small.status, 409);
  EXPECT_THAT(deep_small.body, HasSubstr("nests at most"));
  const HttpReply utf8 =
      Call("POST", "/api/command", "{\"op\":\"claim\",\"request_id\":\"\xff\xfe\"}", Alice());
  EXPECT_EQ(utf8.status, 409);
  // Over the WebSocket: a message over the limit closes that page's connection, nothing else.
  BoundedWebSocket ws;
  ASSERT_TRUE(
      ws.Connect(server->port(), "/ws", 5.0, {{"Authorization", std::string("Bearer ") + kAlice}}));
  ASSERT_TRUE(ws.Read().has_value());  // hello
  (void)ws.Write(deep, 5.0);
  bool closed = false;
  for (int i = 0; i < 10 && !closed; ++i) closed = !ws.Read(2.0).has_value();
  EXPECT_TRUE(closed);
  for (int i = 0; i < 100 && Refused("too_large") < 2; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_GE(Refused("too_large"), 2u);
  EXPECT_TRUE(fleet.answers().empty());
  ExpectStillServed();
}

TEST_F(HostileClientTest, AFloodOfCommandsIsRefusedBeyondTheRate) {
  BoundedWebSocket ws;
  ASSERT_TRUE(
      ws.Connect(server->port(), "/ws", 5.0, {{"Authorization", std::string("Bearer ") + kAlice}}));
  ASSERT_TRUE(ws.Read().has_value());  // hello
  const int sent = 200;
  for (int i = 0; i < sent; ++i) {
    ASSERT_TRUE(ws.Write(R"({"op": "policy", "name": "fifo", "seq": )" + std::to_string(i) + "}"));
  }
  int refusals_seen = 0;
  for (int i = 0; i < 3 * sent && refusals_seen == 0; ++i) {
    const auto m = ws.Read(2.0);
    if (!m) break;
    if ((*m)["type"] == "result" && !(*m)["ok"].get<bool>()) {
      EXPECT_THAT((*m)["error"].get<std::string>(), HasSubstr("too many commands"));
      ++refusals_seen;
    }
  }
  for (int i = 0; i < 100 && Refused("rate") + fleet.policy_changes() < sent; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // Sent far faster than 20 a second: the burst (40) and little more are carried out. (Replies
  // beyond the page's 32 queued frames may be dropped, so not every refusal is read.)
  EXPECT_GE(fleet.policy_changes(), 40);
  EXPECT_LE(fleet.policy_changes(), 60);
  EXPECT_EQ(Refused("rate") + fleet.policy_changes(), static_cast<uint64_t>(sent));
  EXPECT_GT(refusals_seen, 0);
  ws.Close();
  ExpectStillServed();
}

// Over HTTP the rate is the operator's: commands past it are answered 429 with the reason, and
// every command sent is either carried out or refused so.
TEST_F(HostileClientTest, HttpCommandsPastTheOperatorsRateAreAnswered429) {
  const int sent = 120;
  int too_many = 0;
  for (int i = 0; i < sent; ++i) {
    const HttpReply r = Call("POST", "/api/command", kPolicy, Alice());
    if (r.status == 429) {
      ++too_many;
      EXPECT_THAT(r.body, HasSubstr("too many commands"));
    } else {
      EXPECT_EQ(r.status, 200) << r.body;
    }
  }
  EXPECT_GT(too_many, 0);
  EXPECT_GE(fleet.policy_changes(), 40);  // the burst
  EXPECT_EQ(fleet.policy_changes() + too_many, sent);
  EXPECT_EQ(Refused("rate"), static_cast<uint64_t>(too_many));
}

// Each page has a rate of its own: one that floods does not use up another's.
TEST_F(HostileClientTest, APageThatFloodsDoesNotUseUpAnotherPagesRate) {
  const HttpHeaders alice = {{"Authorization", std::string("Bearer ") + kAlice}};
  BoundedWebSocket flood, other;
  ASSERT_TRUE(flood.Connect(server->port(), "/ws", 5.0, alice));
  ASSERT_TRUE(flood.Read().has_value());  // hello
  ASSERT_TRUE(other.Connect(server->port(), "/ws", 5.0, alice));
  ASSERT_TRUE(other.Read().has_value());
  for (int i = 0; i < 200; ++i) ASSERT_TRUE(flood.Write(kPolicy));
  for (int i = 0; i < 100 && Refused("rate") + fleet.policy_changes() < 200; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_GT(Refused("rate"), 0u);
  const int before = fleet.policy_changes();
  ASSERT_TRUE(other.Write(R"({"op": "policy", "name": "robot-rr"})"));
  for (int i = 0; i < 100 && fleet.policy_changes() == before; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(fleet.policy_changes(), before + 1);
  EXPECT_EQ(fleet.policy(), "robot-rr");
  flood.Close();
  other.Close();
}

// The token names the operator: ?operator= names nobody, whatever token comes with it.
TEST_F(HostileClientTest, TheOperatorIsWhomTheTokenNamesWhateverTheQuerySays) {
  BoundedWebSocket ws;
  ASSERT_TRUE(ws.Connect(server->port(), "/ws?operator=alice", 5.0,
                         {{"Authorization", std::string("Bearer ") + kWatcher}}));
  const auto hello = ws.Read();
  ASSERT_TRUE(hello.has_value());
  EXPECT_EQ((*hello)["operator"], "watcher");
  ws.Close();
  const HttpReply r =
      Call("POST", "/api/command?operator=alice",
           R"({"op": "answer", "request_id": "a", "reach": true})", BearerToken(kWatcher));
  EXPECT_EQ(r.status, 409);
  EXPECT_THAT(r.body, HasSubstr("only watches"));  // refused as the watcher, not as alice
  EXPECT_TRUE(fleet.answers().empty());
}

// Values in a query are checked, refused with the reason, never altered into others.
TEST_F(HostileClientTest, AQueryValueThatIsNotPlainIsRefusedNotAltered) {
  for (const char* target :
       {"/api/snapshot?robot=a%20b", "/api/snapshot?robot=r1;drop", "/api/snapshot?head=5x",
        "/api/snapshot?count=-1", "/api/snapshot?request=a%00b", "/api/snapshot?request=a%0A[info]",
        "/api/snapshot?show=everyone"}) {
    const HttpReply r = Call("GET", target, "", Alice());
    EXPECT_EQ(r.status, 400) << target;
    EXPECT_FALSE(r.body.empty()) << target;
  }
  // Any id the wire allows travels percent-encoded (guidefleet answer encodes it).
  for (const char* target : {"/api/snapshot?robot=r1", "/api/snapshot?head=5&request=a",
                             "/api/snapshot?request=r%201%2Fcaf%C3%A9%2F1",
                             "/api/snapshot?show=waiting&first=0&count=10"}) {
    EXPECT_EQ(Call("GET", target, "", Alice()).status, 200) << target;
  }
}

TEST_F(HostileClientTest, ConnectionsBeyondTheLimitAreToldSoAndTheLimitComesBack) {
  namespace net = boost::asio;
  net::io_context ioc;
  std::vector<net::ip::tcp::socket> idle;
  const net::ip::tcp::endpoint at(net::ip::make_address("127.0.0.1"), server->port());
  for (int i = 0; i < 8; ++i) {
    idle.emplace_back(ioc);
    idle.back().connect(at);
  }
  // The ninth is answered 503 while the eight hold their places.
  bool refused = false;
  for (int i = 0; i < 50 && !refused; ++i) {
    auto r = HttpCall("127.0.0.1", server->port(), "GET", "/api/snapshot", "", 5.0, Alice());
    refused = r.ok() && r->status == 503;
    if (!refused) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(refused);
  EXPECT_GE(Refused("connections"), 1u);
  for (auto& s : idle) s.close();
  bool served = false;
  for (int i = 0; i < 100 && !served; ++i) {
    auto r = HttpCall("127.0.0.1", server->port(), "GET", "/api/snapshot", "", 5.0, Alice());
    served = r.ok() && r->status == 200;
    if (!served) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_TRUE(served) << "the places of closed connections never came back";
}

// A client that sends part of a request and then nothing (holding one of the connections) is
// cut off once the request time is up and counted; one that sends nothing is simply closed.
TEST_F(HostileClientTest, ASlowClientHoldingAPlaceIsCutOffAfterTheRequestTime) {
  TerminalOptions o;
  o.port = 0;
  o.tokens = {{kAlice, {"alice", true}}};
  o.request_timeout_s = 0.5;
  auto started = TerminalServer::Start(o, fleet, fleet);
  ASSERT_TRUE(started.ok()) << started.message();
  std::unique_ptr<TerminalServer> quick = std::move(started).value();
  namespace net = boost::asio;
  net::io_context ioc;
  const net::ip::tcp::endpoint at(net::ip::make_address("127.0.0.1"), quick->port());
  net::ip::tcp::socket slow(ioc), silent(ioc);
  slow.connect(at);
  silent.connect(at);
  net::write(slow, net::buffer(std::string("GET /api/snapshot HTTP/1.1\r\nHost: 127.0.0.1\r\n")));
  const auto t0 = std::chrono::steady_clock::now();
  auto closed_within = [&](net::ip::tcp::socket& s) {
    char byte = 0;
    boost::system::error_code ec;
    (void)s.read_some(net::buffer(&byte, 1), ec);  // blocks until the server closes it
    return ec == net::error::eof || ec == net::error::connection_reset;
  };
  EXPECT_TRUE(closed_within(slow));
  EXPECT_TRUE(closed_within(silent));
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(took, 5.0);
  // Beast's timer closes the socket before the read handler runs and counts the refusal, so
  // the client can see the close first: wait for the count (bounded), then check it exactly.
  auto idle_refusals = [&] {
    const auto all = quick->refusals();
    const auto it = all.find("idle");
    return it == all.end() ? uint64_t{0} : it->second;
  };
  for (int i = 0; i < 100 && idle_refusals() < 1; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(idle_refusals(), 1u);  // the slow one; the silent one only idled
  auto r = HttpCall("127.0.0.1", quick->port(), "GET", "/api/snapshot", "", 5.0, Alice());
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(r->status, 200);
}

TEST_F(HostileClientTest, ARefusedStartIsClear) {
  TerminalOptions none;
  none.port = 0;
  auto no_token = TerminalServer::Start(none, fleet, fleet);
  ASSERT_FALSE(no_token.ok());
  EXPECT_THAT(no_token.message(), HasSubstr("no access token"));
  TerminalOptions wide;
  wide.bind = "192.0.2.1";  // RFC 5737: refused before any bind
  wide.port = 0;
  wide.tokens = {{kAlice, {"alice", true}}};
  auto plain = TerminalServer::Start(wide, fleet, fleet);
  ASSERT_FALSE(plain.ok());
  EXPECT_THAT(plain.message(), HasSubstr("needs TLS"));
}

}  // namespace
}  // namespace gf::terminal

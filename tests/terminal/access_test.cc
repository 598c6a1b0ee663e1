// The terminal's admission rules (terminal/access.h), its tokens, its command rate and its token
// file, without sockets.
#include <set>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <terminal/access.h>
#include <terminal/access_token.h>
#include <terminal/command_rate.h>
#include <terminal/token_file.h>

#include "../support/scratch_dir.h"

namespace gf::terminal {
namespace {

using ::testing::HasSubstr;

constexpr char kAlice[] = "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa";
constexpr char kWatcher[] = "wwwwwwwwwwwwwwwwwwwwwwwwwwwwwwww";
// RequestFacts views its headers: these outlive every use.
const std::string kBearerAlice = std::string("Bearer ") + kAlice;
const std::string kLowerBearerAlice = std::string("bearer ") + kAlice;

AccessRules Rules() {
  AccessRules r;
  r.tokens = {{kAlice, {"alice", true}}, {kWatcher, {"watcher", false}}};
  r.port = 8080;
  r.bind = "127.0.0.1";
  return r;
}

RequestFacts Page(std::string_view host = "127.0.0.1:8080") {
  RequestFacts f;
  f.kind = RequestKind::kPage;
  f.host = host;
  return f;
}

TEST(AccessTest, ATokenIsNeededAndNamesTheOperator) {
  RequestFacts f = Page();
  Verdict v = Admit(Rules(), f);
  EXPECT_EQ(v.status, 401);
  EXPECT_EQ(v.kind, "token");
  EXPECT_THAT(v.reason, HasSubstr("open the address guidefleet printed"));
  f.authorization = "Bearer aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaab";
  EXPECT_EQ(Admit(Rules(), f).status, 401);
  f.authorization = "Bearer aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa";  // one short
  EXPECT_EQ(Admit(Rules(), f).status, 401);
  f.authorization = kLowerBearerAlice;
  v = Admit(Rules(), f);
  ASSERT_EQ(v.status, 200) << v.reason;
  EXPECT_EQ(v.grant->operator_id, "alice");
  EXPECT_TRUE(v.grant->answers);
  EXPECT_FALSE(v.token_in_address);
  f.authorization = "";
  const std::string cookie = std::string("other=1; guidefleet-8080=") + kWatcher + "; x=2";
  f.cookie = cookie;
  v = Admit(Rules(), f);
  ASSERT_EQ(v.status, 200);
  EXPECT_EQ(v.grant->operator_id, "watcher");
  EXPECT_FALSE(v.grant->answers);
  // Another terminal's cookie on this host is not this one's.
  const std::string other = std::string("guidefleet-9090=") + kAlice;
  f.cookie = other;
  EXPECT_EQ(Admit(Rules(), f).status, 401);
}

TEST(AccessTest, APageOpenedWithItsTokenIsGivenTheCookieAndSentOnWithoutIt) {
  RequestFacts f = Page();
  f.query_token = kAlice;
  const Verdict v = Admit(Rules(), f);
  ASSERT_EQ(v.status, 200);
  EXPECT_TRUE(v.token_in_address);
  EXPECT_EQ(v.token, kAlice);
  EXPECT_EQ(TokenCookie(Rules(), v.token),
            std::string("guidefleet-8080=") + kAlice + "; Path=/; HttpOnly; SameSite=Strict");
  AccessRules tls = Rules();
  tls.tls = true;
  EXPECT_THAT(TokenCookie(tls, kAlice), HasSubstr("; Secure"));
  f.kind = RequestKind::kWebSocket;  // not a page: let in, no redirect
  EXPECT_FALSE(Admit(Rules(), f).token_in_address);
}

TEST(AccessTest, HostMustNameThisServer) {
  RequestFacts f = Page();
  f.authorization = kBearerAlice;
  for (const char* ok : {"127.0.0.1:8080", "localhost:8080", "LOCALHOST:8080", "[::1]:8080"}) {
    f.host = ok;
    EXPECT_EQ(Admit(Rules(), f).status, 200) << ok;
  }
  for (const char* bad : {"attacker.example:8080", "127.0.0.1:9090", "127.0.0.1", "",
                          "127.0.0.1:80800", "[::1", "evil.example", "127.0.0.1:8080/x"}) {
    f.host = bad;
    const Verdict v = Admit(Rules(), f);
    EXPECT_NE(v.status, 200) << bad;
    EXPECT_EQ(v.kind, "host") << bad;
  }
  AccessRules lab = Rules();
  lab.hosts = {"Lab-PC"};
  lab.bind = "10.1.2.3";
  f.host = "lab-pc:8080";
  EXPECT_EQ(Admit(lab, f).status, 200);
  f.host = "10.1.2.3:8080";
  EXPECT_EQ(Admit(lab, f).status, 200);
  lab.port = 80;
  f.host = "lab-pc";  // the scheme's default port may go unsaid
  EXPECT_EQ(Admit(lab, f).status, 200);
}

TEST(AccessTest, AForeignOriginIsRefusedEvenWithTheToken) {
  RequestFacts f = Page();
  f.kind = RequestKind::kWebSocket;
  f.authorization = kBearerAlice;
  for (const char* ok : {"http://127.0.0.1:8080", "http://localhost:8080"}) {
    f.origin = ok;
    EXPECT_EQ(Admit(Rules(), f).status, 200) << ok;
  }
  for (const char* bad : {"https://evil.example", "http://127.0.0.1:9999", "https://127.0.0.1:8080",
                          "null", "http://127.0.0.1.evil.example:8080", "file://"}) {
    f.origin = bad;
    const Verdict v = Admit(Rules(), f);
    EXPECT_EQ(v.status, 403) << bad;
    EXPECT_EQ(v.kind, "origin") << bad;
  }
  AccessRules more = Rules();
  more.origins = {"https://dashboard.lab:9000"};
  f.origin = "https://dashboard.lab:9000";
  EXPECT_EQ(Admit(more, f).status, 200);
}

TEST(AccessTest, ACommandIsJson) {
  RequestFacts f = Page();
  f.kind = RequestKind::kCommand;
  f.authorization = kBearerAlice;
  for (const char* bad : {"", "text/plain", "application/x-www-form-urlencoded",
                          "multipart/form-data; boundary=x", "application/jsonp"}) {
    f.content_type = bad;
    const Verdict v = Admit(Rules(), f);
    EXPECT_EQ(v.status, 415) << bad;
  }
  f.content_type = "Application/JSON; charset=utf-8";
  EXPECT_EQ(Admit(Rules(), f).status, 200);
}

TEST(AccessTokenTest, TokensAreFreshHexAndComparedWhole) {
  std::set<std::string> seen;
  for (int i = 0; i < 100; ++i) {
    auto t = NewAccessToken();
    ASSERT_TRUE(t.ok());
    EXPECT_EQ(t->size(), 32u);
    EXPECT_EQ(t->find_first_not_of("0123456789abcdef"), std::string::npos);
    seen.insert(*t);
  }
  EXPECT_EQ(seen.size(), 100u);
  EXPECT_TRUE(SameToken("abc", "abc"));
  EXPECT_FALSE(SameToken("abc", "abd"));
  EXPECT_FALSE(SameToken("abc", "abcd"));
  EXPECT_FALSE(SameToken("", "a"));
}

TEST(CommandRateTest, ABurstThenTheSteadyRate) {
  CommandRate rate(10.0, 5.0);
  int allowed = 0;
  for (int i = 0; i < 20; ++i) allowed += rate.Allow(100.0) ? 1 : 0;
  EXPECT_EQ(allowed, 5);
  EXPECT_FALSE(rate.Allow(100.05));  // half a command earned
  EXPECT_TRUE(rate.Allow(100.1));
  allowed = 0;
  for (int i = 0; i < 100; ++i) allowed += rate.Allow(100.1 + 0.01 * (i + 1)) ? 1 : 0;
  EXPECT_NEAR(allowed, 10, 1);     // one second at 10 a second
  EXPECT_FALSE(rate.Allow(50.0));  // a clock that goes back earns nothing
}

TEST(TokenFileTest, WrittenForItsOwnerOnlyAndReadByOperator) {
  gf::testing::ScratchDir dir("token_file");
  const std::string path = (dir / "deep/er/terminal-8080.json").string();
  ASSERT_TRUE(WriteTokenFile(path, "http://127.0.0.1:8080/",
                             {{kWatcher, {"watcher", false}}, {kAlice, {"alice", true}}})
                  .ok());
  struct stat st {};
  ASSERT_EQ(stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  ASSERT_EQ(stat((dir / "deep/er").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0700u);
  auto first = ReadTokenFile(path, "");
  ASSERT_TRUE(first.ok()) << first.message();
  EXPECT_EQ(*first, kAlice);  // the first that answers
  EXPECT_EQ(*ReadTokenFile(path, "watcher"), kWatcher);
  auto nobody = ReadTokenFile(path, "bob");
  ASSERT_FALSE(nobody.ok());
  EXPECT_THAT(nobody.message(), HasSubstr("no operator 'bob'"));
  ASSERT_EQ(chmod(path.c_str(), 0644), 0);
  auto open = ReadTokenFile(path, "");
  ASSERT_FALSE(open.ok());
  EXPECT_THAT(open.message(), HasSubstr("open to other users"));
  auto missing = ReadTokenFile((dir / "none.json").string(), "");
  ASSERT_FALSE(missing.ok());
  EXPECT_THAT(missing.message(), HasSubstr("give --token"));
  EXPECT_THAT(DefaultTokenFile(8123), HasSubstr("/terminal-8123.json"));
}

}  // namespace
}  // namespace gf::terminal

// The terminal over TLS (required beyond loopback): with a certificate from the lab authority it
// serves https only; a client that trusts the authority is served, one that trusts another
// authority or speaks plain http is not.
#include <chrono>
#include <thread>
#include <utility>  // before Boost.Asio 1.74, whose awaitable.hpp uses std::exchange unincluded

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <security/certificates.h>
#include <security/pem_files.h>

#include <terminal/http_client.h>
#include <terminal/server.h>

#include "../support/scratch_dir.h"
#include "fake_fleet.h"

namespace gf::terminal {
namespace {

using ::testing::HasSubstr;

constexpr char kAlice[] = "0123456789abcdef0123456789abcdef";

struct LabFiles {
  std::string ca, cert, key, other_ca;
};

LabFiles MakeLab(const gf::testing::ScratchDir& dir) {
  security::CertificateRequest ca_request;
  ca_request.common_name = "lab authority";
  ca_request.authority = true;
  auto ca = security::MakeCertificate(ca_request);
  auto other = security::MakeCertificate(ca_request);
  security::CertificateRequest server;
  server.common_name = "localhost";
  server.dns_names = {"localhost"};
  server.ip_addresses = {"127.0.0.1"};
  auto issued = security::MakeCertificate(server, &*ca);
  EXPECT_TRUE(ca.ok() && other.ok() && issued.ok());
  LabFiles f{(dir / "ca.pem").string(), (dir / "terminal.pem").string(),
             (dir / "terminal-key.pem").string(), (dir / "other-ca.pem").string()};
  EXPECT_TRUE(security::WriteCertificateFile(f.ca, ca->certificate_pem).ok());
  EXPECT_TRUE(security::WriteCertificateFile(f.other_ca, other->certificate_pem).ok());
  EXPECT_TRUE(
      security::WriteCertificateFile(f.cert, issued->certificate_pem + ca->certificate_pem).ok());
  EXPECT_TRUE(security::WriteKeyFile(f.key, issued->key_pem).ok());
  return f;
}

TEST(TerminalTlsTest, ServesHttpsToClientsThatTrustItsAuthorityOnly) {
  gf::testing::ScratchDir dir("terminal_tls");
  const LabFiles lab = MakeLab(dir);
  FakeFleet fleet;
  fleet.AddRequest(MakeRequest("a", "r1", 1));
  TerminalOptions o;
  o.port = 0;
  o.tokens = {{kAlice, {"alice", true}}};
  o.tls_cert_file = lab.cert;
  o.tls_key_file = lab.key;
  auto started = TerminalServer::Start(o, fleet, fleet);
  ASSERT_TRUE(started.ok()) << started.message();
  const auto& server = *started;
  EXPECT_THAT(server->url(), HasSubstr("https://127.0.0.1:"));
  const uint16_t port = server->port();
  auto trusted = HttpCall("127.0.0.1", port, "GET", "/api/snapshot", "", 10.0, BearerToken(kAlice),
                          {true, lab.ca});
  ASSERT_TRUE(trusted.ok()) << trusted.message();
  EXPECT_EQ(trusted->status, 200);
  EXPECT_THAT(trusted->body, HasSubstr("\"request_id\":\"a\""));
  // The name called must be on the certificate too.
  auto by_name = HttpCall("localhost", port, "GET", "/api/snapshot", "", 10.0, BearerToken(kAlice),
                          {true, lab.ca});
  ASSERT_TRUE(by_name.ok()) << by_name.message();
  EXPECT_EQ(by_name->status, 200);
  auto untrusted = HttpCall("127.0.0.1", port, "GET", "/api/snapshot", "", 5.0, BearerToken(kAlice),
                            {true, lab.other_ca});
  ASSERT_FALSE(untrusted.ok());
  EXPECT_THAT(untrusted.message(), HasSubstr("certificate verify failed"));
  auto plain = HttpCall("127.0.0.1", port, "GET", "/api/snapshot", "", 5.0, BearerToken(kAlice));
  EXPECT_TRUE(!plain.ok() || plain->status != 200) << "plain http was served";
  // The client can give up before the server's handshake handler has counted the refusal.
  for (int i = 0; i < 100 && server->refusals().count("tls") == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_GE(server->refusals().count("tls"), 1u);
  // TLS does not replace the token.
  auto no_token = HttpCall("127.0.0.1", port, "GET", "/api/snapshot", "", 10.0, {}, {true, lab.ca});
  ASSERT_TRUE(no_token.ok());
  EXPECT_EQ(no_token->status, 401);
}

// 192.0.2.1 (RFC 5737, documentation only) is on no interface here: the TLS checks come before
// the bind, which then fails; no test listens beyond loopback.
TEST(TerminalTlsTest, BeyondLoopbackItStartsWithTlsOrNotAtAll) {
  gf::testing::ScratchDir dir("terminal_tls_wide");
  const LabFiles lab = MakeLab(dir);
  FakeFleet fleet;
  TerminalOptions o;
  o.bind = "192.0.2.1";
  o.port = 0;
  o.tokens = {{kAlice, {"alice", true}}};
  auto refused = TerminalServer::Start(o, fleet, fleet);
  ASSERT_FALSE(refused.ok());
  EXPECT_THAT(refused.message(), HasSubstr("needs TLS"));
  o.tls_cert_file = lab.cert;
  auto half = TerminalServer::Start(o, fleet, fleet);
  ASSERT_FALSE(half.ok());
  EXPECT_THAT(half.message(), HasSubstr("both a certificate and its key"));
  o.tls_key_file = lab.ca;  // not a key
  auto wrong = TerminalServer::Start(o, fleet, fleet);
  ASSERT_FALSE(wrong.ok());
  EXPECT_THAT(wrong.message(), HasSubstr("cannot use the key"));
  o.tls_key_file = lab.key;
  auto unbound = TerminalServer::Start(o, fleet, fleet);
  ASSERT_FALSE(unbound.ok());
  EXPECT_THAT(unbound.message(), HasSubstr("cannot listen on 192.0.2.1"));
}

}  // namespace
}  // namespace gf::terminal

// guidefleet security tls: certificates for the operator terminal beyond loopback, for a lab:
// a lab certificate authority (made once, kept in DIR) and a server certificate it issues for the
// names the terminal is reached by. docs/security.md.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <security/certificates.h>
#include <security/pem_files.h>
#include <unistd.h>

#include <cli/commands.h>

namespace gf::cli {
namespace {

struct TlsArgs {
  std::string dir;
  std::vector<std::string> names;  // DNS names; default: this host's name and localhost
  std::vector<std::string> ips;    // default: 127.0.0.1
  int days = 365;
};

core::Result<security::KeyAndCertificate> LabAuthority(const std::string& dir) {
  const std::string key = dir + "/lab-ca-key.pem", cert = dir + "/lab-ca.pem";
  if (std::filesystem::exists(key) && std::filesystem::exists(cert)) {
    auto k = security::ReadPemFile(key);
    if (!k.ok()) return k.status();
    auto c = security::ReadPemFile(cert);
    if (!c.ok()) return c.status();
    fmt::print(stderr, "using the lab authority in {}\n", cert);
    return security::KeyAndCertificate{*k, *c};
  }
  security::CertificateRequest r;
  r.common_name = "guidefleet lab authority";
  r.authority = true;
  r.valid_days = 3650;
  auto ca = security::MakeCertificate(r);
  if (!ca.ok()) return ca.status();
  if (core::Status s = security::WriteKeyFile(key, ca->key_pem); !s.ok()) return s;
  if (core::Status s = security::WriteCertificateFile(cert, ca->certificate_pem); !s.ok()) return s;
  fmt::print(stderr, "made a lab authority: {} (its key {}, mode 0600)\n", cert, key);
  return ca;
}

int RunTls(TlsArgs args) {
  std::error_code ec;
  std::filesystem::create_directories(args.dir, ec);
  if (ec) {
    fmt::print(stderr, "guidefleet security tls: cannot make {}: {}\n", args.dir, ec.message());
    return 1;
  }
  if (args.names.empty()) {
    char host[256] = {};
    if (gethostname(host, sizeof host - 1) == 0 && host[0] != '\0') args.names.push_back(host);
    args.names.push_back("localhost");
  }
  if (args.ips.empty()) args.ips.push_back("127.0.0.1");
  auto ca = LabAuthority(args.dir);
  if (!ca.ok()) {
    fmt::print(stderr, "guidefleet security tls: {}\n", ca.message());
    return 1;
  }
  security::CertificateRequest r;
  r.common_name = args.names.front();
  r.dns_names = args.names;
  r.ip_addresses = args.ips;
  r.valid_days = args.days;
  auto server = security::MakeCertificate(r, &*ca);
  if (!server.ok()) {
    fmt::print(stderr, "guidefleet security tls: {}\n", server.message());
    return 1;
  }
  // The chain the server presents: its certificate, then the authority's.
  const std::string cert = args.dir + "/terminal.pem", key = args.dir + "/terminal-key.pem";
  if (core::Status s = security::WriteKeyFile(key, server->key_pem); !s.ok()) {
    fmt::print(stderr, "guidefleet security tls: {}\n", s.message());
    return 1;
  }
  if (core::Status s =
          security::WriteCertificateFile(cert, server->certificate_pem + ca->certificate_pem);
      !s.ok()) {
    fmt::print(stderr, "guidefleet security tls: {}\n", s.message());
    return 1;
  }
  std::string names;
  for (const auto& n : args.names) names += (names.empty() ? "" : ", ") + n;
  for (const auto& a : args.ips) names += ", " + a;
  fmt::print("made {} (for {}; {} days) and its key {}\n", cert, names, args.days, key);
  fmt::print(
      "serve it with: guidefleet serve --bind ADDRESS --allow-host NAME --tls-cert {} --tls-key "
      "{}\nbrowsers trust it once {}/lab-ca.pem is imported as an authority\n",
      cert, key, args.dir);
  return 0;
}

}  // namespace

void RegisterSecurityCommands(CLI::App& root, int& exit_code) {
  CLI::App* security =
      root.add_subcommand("security", "Certificates for a fleet beyond one machine");
  security->require_subcommand(1);
  auto t = std::make_shared<TlsArgs>();
  CLI::App* tls = security->add_subcommand(
      "tls", "Make a TLS certificate for the operator terminal (and a lab authority to trust)");
  tls->add_option("dir", t->dir, "Folder for the files (made if missing)")->required();
  tls->add_option("--name", t->names,
                  "A DNS name the terminal is reached by (repeatable; default: this host's name "
                  "and localhost)");
  tls->add_option("--ip", t->ips, "An IP address it is reached by (repeatable; default 127.0.0.1)");
  tls->add_option("--days", t->days, "Days the certificate is valid")
      ->check(CLI::Range(1, 3650))
      ->capture_default_str();
  tls->callback([t, &exit_code] { exit_code = RunTls(*t); });
}

}  // namespace gf::cli

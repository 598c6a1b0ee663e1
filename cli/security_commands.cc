// guidefleet security tls: certificates for the operator terminal beyond loopback, for a lab:
// a lab certificate authority (made once, kept in DIR) and a server certificate it issues for the
// names the terminal is reached by. guidefleet security init: the DDS Security keystore of a
// fleet (security/keystore.h). docs/security.md.
#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <security/certificates.h>
#include <security/keystore.h>
#include <security/pem_files.h>
#include <unistd.h>

#include <cli/commands.h>
#include <hardware/ros_access.h>
#include <hardware/topics.h>
#include <idl/message_checks.h>
#include <idl/wire_roles.h>
#include <orchestrator/robot_spec.h>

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

struct InitArgs {
  std::string dir;
  std::vector<std::string> robots;      // ids, or one count N for r1..rN
  std::vector<std::string> ros_robots;  // ID:NS (or ID): robot ID is a ROS 2 robot on /NS
  int days = 365;
};

// The robots named: "4" means r1..r4, as `run --robots 4` starts them.
std::vector<std::string> RobotIds(const std::vector<std::string>& given) {
  if (given.size() == 1 && !given[0].empty() &&
      given[0].find_first_not_of("0123456789") == std::string::npos && given[0].size() < 5) {
    std::vector<std::string> ids;
    for (int i = 1; i <= std::stoi(given[0]); ++i) ids.push_back(orchestrator::LocalRobotId(i));
    return ids;
  }
  return given;
}

// A participant of the fleet's wire: what idl/wire_roles.h says its role writes and reads.
security::DdsGrant GrantFor(idl::WireRole role, const std::string& name) {
  const idl::WireAccess access = idl::AccessOf(role, name);
  return {name,
          "",
          {{access.publish_topics, {access.publish_partition}}},
          {{access.subscribe_topics, {access.subscribe_partition}}}};
}

// What `side` of ROS 2 robot `ns` writes and reads (hardware/ros_access.h), default partition.
void AddRosCriteria(security::DdsGrant& grant, hardware::RosSide side, const std::string& ns) {
  const hardware::RosAccess access = hardware::RosAccessOf(side, ns);
  grant.publish.push_back({access.publish, {}});
  if (!access.subscribe.empty()) grant.subscribe.push_back({access.subscribe, {}});
}

// "r2:arm2" -> {"r2", "arm2"}; "r2" -> {"r2", "r2"}.
std::pair<std::string, std::string> RosRobot(const std::string& given) {
  const size_t colon = given.find(':');
  if (colon == std::string::npos) return {given, given};
  return {given.substr(0, colon), given.substr(colon + 1)};
}

int RunInit(const InitArgs& args) {
  const std::vector<std::string> robots = RobotIds(args.robots);
  security::KeystoreRequest request;
  request.dir = args.dir;
  request.valid_days = args.days;
  std::map<std::string, std::string> writes;  // participant -> what it writes, said when made
  request.participants.push_back(GrantFor(idl::WireRole::kOrchestrator, "orchestrator"));
  writes["orchestrator"] = "jobs, cancellations and answers, in partition fleet";
  std::map<std::string, std::string> ros;  // robot id -> its ROS 2 namespace
  for (const std::string& given : args.ros_robots) {
    const auto [id, ns] = RosRobot(given);
    if (const std::string why = hardware::CheckNamespace(ns); !why.empty()) {
      fmt::print(stderr, "guidefleet security init: {}\n", why);
      return 2;
    }
    if (std::find(robots.begin(), robots.end(), id) == robots.end()) {
      fmt::print(stderr, "guidefleet security init: --ros-robots names '{}', not one of --robots\n",
                 idl::Printable(id));
      return 2;
    }
    ros[id] = ns;
  }
  for (const std::string& id : robots) {
    // The other participants' names are reserved: orchestrator, estop, ros-NS.
    const bool reserved =
        id == "orchestrator" || id == hardware::kEstopParticipant || id.rfind("ros-", 0) == 0;
    if (reserved || !idl::RobotIdOk(id) || !security::ParticipantNameOk(id)) {
      fmt::print(stderr,
                 "guidefleet security init: '{}' cannot be a robot's participant: use 1-64 of "
                 "A-Z a-z 0-9 _ . - (not 'orchestrator' or 'estop', not starting with 'ros-')\n",
                 idl::Printable(id));
      return 2;
    }
    security::DdsGrant grant = GrantFor(idl::WireRole::kRobot, id);
    writes[id] = "its own samples only, in partition " + idl::RobotPartition(id);
    if (auto it = ros.find(id); it != ros.end()) {
      // The worker's link to its ROS 2 robot speaks with the worker's identity.
      AddRosCriteria(grant, hardware::RosSide::kLink, it->second);
      writes[id] += ", and the velocities and setups of ROS 2 robot /" + it->second;
      security::DdsGrant robot_side{hardware::RobotSideParticipant(it->second), "", {}, {}};
      AddRosCriteria(robot_side, hardware::RosSide::kRobot, it->second);
      writes[robot_side.name] =
          "the motion capture of ROS 2 robot /" + it->second + ": its driver or twin";
      request.participants.push_back(std::move(robot_side));
    }
    request.participants.push_back(std::move(grant));
  }
  if (!ros.empty()) {
    security::DdsGrant estop{hardware::kEstopParticipant, "", {}, {}};
    AddRosCriteria(estop, hardware::RosSide::kEstop, "");
    writes[estop.name] = "any ROS 2 robot's emergency stop";
    request.participants.push_back(std::move(estop));
  }
  auto made = security::MakeKeystore(request);
  if (!made.ok()) {
    fmt::print(stderr, "guidefleet security init: {}\n", made.message());
    return 1;
  }
  fmt::print("{} the identity and permissions authorities in {}\n",
             made->made_authorities ? "made" : "used", args.dir);
  fmt::print(
      "signed the governance: {}/governance.p7s (authenticated participants only; "
      "discovery, liveliness and every topic encrypted)\n",
      args.dir);
  for (const std::string& name : made->participants) {
    fmt::print("  {}: {}/participants/{}/ (writes {}; valid {} days)\n", name, args.dir, name,
               writes[name], args.days);
  }
  fmt::print(
      "use it with: guidefleet run --security {0} ... (its local workers too), or "
      "guidefleet serve --security {0} and guidefleet worker --robot-id ID --security {0}\n",
      args.dir);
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

  auto i = std::make_shared<InitArgs>();
  CLI::App* init = security->add_subcommand(
      "init",
      "Make a DDS Security keystore: authorities, signed governance, and a certificate and signed "
      "permissions for the orchestrator and each robot (docs/security.md)");
  init->add_option("dir", i->dir,
                   "Folder for the keystore (made if missing; existing "
                   "authorities in it are kept, so robots can be added later)")
      ->required();
  init->add_option("--robots", i->robots,
                   "The robots' ids, comma-separated (r1,r2,...), or a count N for r1..rN")
      ->delimiter(',')
      ->required();
  init->add_option("--ros-robots", i->ros_robots,
                   "The robots that are ROS 2 robots, as ID:NAMESPACE (or ID, for namespace ID), "
                   "comma-separated: robot ID's worker may drive /NAMESPACE, a participant "
                   "ros-NAMESPACE is made for the robot side (its driver, or `twin --security`), "
                   "and one named estop for `estop --security`")
      ->delimiter(',');
  init->add_option("--days", i->days, "Days the certificates and permissions are valid")
      ->check(CLI::Range(1, 3650))
      ->capture_default_str();
  init->callback([i, &exit_code] { exit_code = RunInit(*i); });
}

}  // namespace gf::cli

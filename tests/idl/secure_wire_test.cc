// DDS Security on the real wire, over loopback: a keystore made by `guidefleet security init`, a
// secured orchestrator in this process, and robots and impostors in processes of their own
// (bus_peer): the secured robot is heard; a participant with no certificate, one using r2's
// certificate to speak as r1 (with r2's permissions, or with permissions its own authority signed),
// and r2 naming r1 in its samples are not, and nothing they send reaches a handler.
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <security/certificates.h>
#include <security/dds_documents.h>
#include <security/keystore.h>
#include <security/pem_files.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <idl/dds_bus.h>
#include <idl/wire_roles.h>

#include "../support/dds_domain.h"

namespace gf::idl {
namespace {

namespace fs = std::filesystem;

std::string Joined(const DdsSecurity& s) {
  return s.identity_ca + "," + s.identity_certificate + "," + s.private_key + "," +
         s.permissions_ca + "," + s.governance + "," + s.permissions;
}

// A bus_peer process: its pid, and what it printed (stdout and stderr) once it has exited.
class Peer {
 public:
  explicit Peer(std::vector<std::string> args) {
    int out[2];
    EXPECT_EQ(pipe(out), 0);
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], STDOUT_FILENO);
      dup2(out[1], STDERR_FILENO);
      close(out[0]);
      close(out[1]);
      std::vector<char*> argv = {const_cast<char*>(GUIDEFLEET_BUS_PEER)};
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(GUIDEFLEET_BUS_PEER, argv.data());
      _exit(127);
    }
    close(out[1]);
    out_ = out[0];
  }
  ~Peer() {
    if (pid_ > 0 && waitpid(pid_, nullptr, WNOHANG) == 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    close(out_);
  }
  Peer(const Peer&) = delete;
  Peer& operator=(const Peer&) = delete;

  pid_t pid() const { return pid_; }
  // Waits (at most 20 s) until it prints "ready" (true) or exits (false); output() has what it
  // printed until then - Cyclone DDS's log lines included.
  bool Ready() {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    std::string line;
    char c = 0;
    while (std::chrono::steady_clock::now() < deadline && read(out_, &c, 1) == 1) {
      output_.push_back(c);
      if (c != '\n') {
        line.push_back(c);
      } else if (line == "ready") {
        return true;
      } else {
        line.clear();
      }
    }
    return false;
  }
  const std::string& output() const { return output_; }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  std::string output_;
};

class SecureWireTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gf-keystore-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    const std::string init = std::string(GUIDEFLEET_BINARY) + " security init " + dir_.string() +
                             " --robots r1,r2 > /dev/null";
    ASSERT_EQ(std::system(init.c_str()), 0) << init;
    domain_ = testing::ExclusiveDomain();

    DdsOptions options{domain_, "", security::FilesOf(dir_.string(), "orchestrator")};
    auto bus = DdsBus::Create(options, WireRole::kOrchestrator, "orchestrator");
    ASSERT_TRUE(bus.ok()) << bus.message();
    orchestrator_ = std::move(bus).value();
    orchestrator_->Subscribe([this](const WorkerAnnouncement& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      heard_.push_back(m);
      changed_.notify_all();
    });
    ASSERT_TRUE(orchestrator_->Start().ok());
  }
  void TearDown() override {
    orchestrator_.reset();
    fs::remove_all(dir_);
  }

  std::vector<std::string> PeerArgs(const std::string& id, const DdsSecurity& security,
                                    const std::string& claim = "") {
    std::vector<std::string> args = {id, std::to_string(domain_)};
    if (!claim.empty()) args.insert(args.end(), {"--claim", claim});
    if (security.enabled()) args.insert(args.end(), {"--security", Joined(security)});
    return args;
  }

  // Waits (bounded) until an announcement from `pid` is heard.
  bool HeardFrom(pid_t pid, double timeout_s) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
      for (const WorkerAnnouncement& m : heard_)
        if (m.pid == pid) return true;
      return false;
    });
  }
  std::vector<WorkerAnnouncement> Heard() {
    std::lock_guard<std::mutex> lock(mutex_);
    return heard_;
  }

  fs::path dir_;
  uint32_t domain_ = 0;
  std::unique_ptr<Bus> orchestrator_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<WorkerAnnouncement> heard_;
};

// How long an impostor gets, after the real robot has been heard, to be heard too: discovery and
// the authentication handshake on loopback take well under a second.
constexpr double kGraceS = 3.0;

TEST_F(SecureWireTest, TheSecuredRobotIsHeardAndOneWithoutACertificateIsNot) {
  Peer robot(PeerArgs("r1", security::FilesOf(dir_.string(), "r1")));
  Peer stranger(PeerArgs("r1", DdsSecurity{}));
  ASSERT_TRUE(robot.Ready()) << robot.output();
  ASSERT_TRUE(stranger.Ready()) << stranger.output();
  ASSERT_TRUE(HeardFrom(robot.pid(), 20.0));
  EXPECT_FALSE(HeardFrom(stranger.pid(), kGraceS));
  for (const WorkerAnnouncement& m : Heard()) EXPECT_EQ(m.pid, robot.pid());
  EXPECT_EQ(orchestrator_->stats().delivered, 1u);
}

TEST_F(SecureWireTest, ACertificateForR2CannotSpeakAsR1) {
  const DdsSecurity r2 = security::FilesOf(dir_.string(), "r2");
  // r2's own permissions do not let it write in r1's partition: its bus cannot even be made.
  Peer honest_permissions(PeerArgs("r1", r2));
  EXPECT_FALSE(honest_permissions.Ready());
  EXPECT_NE(honest_permissions.output().find("permissions do not allow"), std::string::npos)
      << honest_permissions.output();

  // Permissions that grant every partition, signed (with a copy of the governance) by an
  // authority of the impostor's own: its plugins accept them, the orchestrator's do not.
  security::CertificateRequest ca_request;
  ca_request.common_name = "impostor authority";
  ca_request.authority = true;
  auto impostor_ca = security::MakeCertificate(ca_request);
  ASSERT_TRUE(impostor_ca.ok());
  const WireAccess r2_access = AccessOf(WireRole::kRobot, "r2");
  const security::DdsGrant everything{"r2",
                                      "CN=r2,O=guidefleet",
                                      {{r2_access.publish_topics, {"*"}}},
                                      {{r2_access.subscribe_topics, {"*"}}}};
  const auto now = std::chrono::system_clock::now();
  auto forged =
      security::SignSmime(security::PermissionsXml(everything, now - std::chrono::hours(1),
                                                   now + std::chrono::hours(1)),
                          *impostor_ca);
  ASSERT_TRUE(forged.ok());
  auto forged_governance = security::SignSmime(security::GovernanceXml(), *impostor_ca);
  ASSERT_TRUE(forged_governance.ok());
  const std::string forged_ca = (dir_ / "impostor_ca.pem").string();
  const std::string forged_governance_file = (dir_ / "impostor_governance.p7s").string();
  ASSERT_TRUE(security::WriteCertificateFile(forged_governance_file, *forged_governance).ok());
  const std::string forged_permissions = (dir_ / "impostor_permissions.p7s").string();
  ASSERT_TRUE(security::WriteCertificateFile(forged_ca, impostor_ca->certificate_pem).ok());
  ASSERT_TRUE(security::WriteCertificateFile(forged_permissions, *forged).ok());
  DdsSecurity impostor = r2;
  impostor.permissions_ca = forged_ca;
  impostor.permissions = forged_permissions;
  impostor.governance = forged_governance_file;
  Peer self_granted(PeerArgs("r1", impostor));

  Peer robot(PeerArgs("r1", security::FilesOf(dir_.string(), "r1")));
  ASSERT_TRUE(self_granted.Ready()) << self_granted.output();
  ASSERT_TRUE(robot.Ready()) << robot.output();
  ASSERT_TRUE(HeardFrom(robot.pid(), 20.0));
  // r2 with its own files, in its own partition, naming r1 in the sample. It starts once r1 was
  // heard: the announcements of one robot id share an instance kept one deep, so a claimant
  // heard at the same moment as r1 could be replaced by r1's sample before the bus reads it.
  Peer claimant(PeerArgs("r2", r2, "r1"));
  ASSERT_TRUE(claimant.Ready()) << claimant.output();
  EXPECT_FALSE(HeardFrom(self_granted.pid(), kGraceS));
  EXPECT_FALSE(HeardFrom(claimant.pid(), 0.1));
  for (int k = 0; k < 200 && orchestrator_->stats().misattributed == 0; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  for (const WorkerAnnouncement& m : Heard()) EXPECT_EQ(m.pid, robot.pid());
  // The claimant was authenticated and matched (its partition is its own): its sample arrived
  // and was refused as not from the robot it names.
  const BusStats stats = orchestrator_->stats();
  EXPECT_EQ(stats.misattributed, 1u)
      << "delivered " << stats.delivered << ", stale " << stats.stale << ", ahead " << stats.ahead
      << ", malformed " << stats.malformed;
  EXPECT_EQ(stats.delivered, 1u);
}

}  // namespace
}  // namespace gf::idl

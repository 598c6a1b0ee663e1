#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <idl/dds_bus.h>

#include "../support/dds_domain.h"
#include "../support/inbox.h"

extern char** environ;

namespace gf::idl {
namespace {

// Each test on a domain of its own, so that tests running in parallel never hear each other.
uint32_t TestDomain() { return gf::testing::ExclusiveDomain(); }

using gf::testing::Inbox;

std::unique_ptr<Bus> MakeBus(uint32_t domain, const std::string& id) {
  DdsOptions options;
  options.domain_id = domain;
  auto bus = DdsBus::Create(options,
                            id == "orchestrator" ? WireRole::kOrchestrator : WireRole::kRobot, id);
  EXPECT_TRUE(bus.ok()) << bus.message();
  return std::move(bus).value();
}

TEST(TransportTest, LoopbackConfigurationIsBuiltIn) {
  const std::string xml = LoopbackConfigXml();
  EXPECT_NE(xml.find("<NetworkInterface name=\"lo\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos);
  EXPECT_NE(xml.find("<Peer address=\"127.0.0.1\"/>"), std::string::npos);
  // A participant answers another's first announcement once; after that it is announced every
  // SPDPInterval. 5 s (Cyclone's default is 30 s) bounds how long one lost packet on a loaded
  // machine can keep two participants apart, such as a robot from its held emergency stop.
  EXPECT_NE(xml.find("<SPDPInterval>5 s</SPDPInterval>"), std::string::npos);
}

TEST(TransportTest, MessagesRoundTripBetweenTwoParticipants) {
  const uint32_t domain = TestDomain();
  auto orchestrator = MakeBus(domain, "orchestrator");
  auto worker = MakeBus(domain, "r1");
  Inbox<GuidanceRequest> requests;
  Inbox<PoseSample> poses;
  orchestrator->Subscribe(requests.Handler());
  orchestrator->Subscribe(poses.Handler());
  ASSERT_TRUE(orchestrator->Start().ok());
  ASSERT_TRUE(worker->Start().ok());
  ASSERT_TRUE(worker->WaitForReaders(Topic::kGuidanceRequest, 1, 10.0));

  GuidanceRequest r;
  r.request_id = "r1-1";
  r.job_id = "job-7";
  r.observation_json = "{\"objects\": []}";
  r.time_left_s = 250.5;
  r.actions_so_far = 3;
  r.last_outcome = "push_failed";
  ASSERT_TRUE(worker->Publish(r).ok());
  ASSERT_TRUE(requests.WaitFor(1));
  const GuidanceRequest got = requests.Items().front();
  EXPECT_EQ(got.header.robot_id, "r1");  // filled in from the sender
  EXPECT_GT(got.header.seq, 0u);
  EXPECT_GT(got.header.stamp_ns, 0);
  EXPECT_EQ(got.request_id, "r1-1");
  EXPECT_EQ(got.observation_json, r.observation_json);
  EXPECT_DOUBLE_EQ(got.time_left_s, 250.5);
  EXPECT_EQ(got.actions_so_far, 3u);
  EXPECT_EQ(got.last_outcome, "push_failed");
}

// Requests are transient-local and keyed by request id: without retiring, a worker's writer keeps
// every request it ever asked for an orchestrator that matches later (a restarted one, which would
// refuse them all as not its job). A retired request is still delivered to the readers matched
// now, and no longer to one that matches later; one not retired still is.
TEST(TransportTest, ARetiredRequestIsDeliveredButNotKeptForAReaderThatMatchesLater) {
  const uint32_t domain = TestDomain();
  auto first = MakeBus(domain, "orchestrator");
  auto worker = MakeBus(domain, "r1");
  Inbox<GuidanceRequest> heard_first;
  first->Subscribe(heard_first.Handler());
  ASSERT_TRUE(first->Start().ok());
  ASSERT_TRUE(worker->Start().ok());
  ASSERT_TRUE(worker->WaitForReaders(Topic::kGuidanceRequest, 1, 10.0));
  GuidanceRequest r;
  r.job_id = "j1";
  r.request_id = "r1/j1/1";
  ASSERT_TRUE(worker->Publish(r).ok());
  worker->Retire(r.request_id);  // at once: still delivered to `first`
  worker->Retire("never-written");
  r.request_id = "r1/j1/2";
  ASSERT_TRUE(worker->Publish(r).ok());
  EXPECT_EQ(worker->UnretiredRequests(), 1u);
  ASSERT_TRUE(heard_first.WaitFor(2));
  EXPECT_EQ(heard_first.Items()[0].request_id, "r1/j1/1");
  EXPECT_EQ(heard_first.Items()[1].request_id, "r1/j1/2");

  // A reader that matches now is handed the kept request only (a writer's history is delivered in
  // the order it was written, so the retired one would have come first).
  auto later = MakeBus(domain, "orchestrator");
  Inbox<GuidanceRequest> heard_later;
  later->Subscribe(heard_later.Handler());
  ASSERT_TRUE(later->Start().ok());
  ASSERT_TRUE(heard_later.WaitFor(1, 10.0));
  EXPECT_EQ(heard_later.Items()[0].request_id, "r1/j1/2");
  EXPECT_EQ(heard_later.Items().size(), 1u);
  worker->RetireFor("r1");
  EXPECT_EQ(worker->UnretiredRequests(), 0u);
}

// A robot's requests go round 16 slots (idl/written_requests.h): many more requests than slots,
// three open at a time, each retired once heard (as when its answer comes), all arrive once and in
// order, and a reader that matches afterwards is handed only the one still open.
TEST(TransportTest, RequestsGoRoundTheirRobotsSlotsAndEveryOneArrivesOnce) {
  const uint32_t domain = TestDomain();
  auto orchestrator = MakeBus(domain, "orchestrator");
  auto worker = MakeBus(domain, "r1");
  Inbox<GuidanceRequest> heard;
  orchestrator->Subscribe(heard.Handler());
  ASSERT_TRUE(orchestrator->Start().ok());
  ASSERT_TRUE(worker->Start().ok());
  ASSERT_TRUE(worker->WaitForReaders(Topic::kGuidanceRequest, 1, 10.0));
  constexpr int kRequests = 3 * 16 + 4;
  GuidanceRequest r;
  r.job_id = "j1";
  for (int i = 0; i < kRequests; ++i) {
    r.request_id = "r1/j1/" + std::to_string(i);
    ASSERT_TRUE(worker->Publish(r).ok());
    if (i % 3 == 2 && i + 1 < kRequests) {
      ASSERT_TRUE(heard.WaitFor(static_cast<size_t>(i + 1), 10.0)) << i;
      for (int k = i - 2; k <= i; ++k) worker->Retire("r1/j1/" + std::to_string(k));
    }
  }
  ASSERT_TRUE(heard.WaitFor(kRequests, 10.0));
  const std::vector<GuidanceRequest> got = heard.Items();
  ASSERT_EQ(got.size(), static_cast<size_t>(kRequests));
  for (int i = 0; i < kRequests; ++i) EXPECT_EQ(got[i].request_id, "r1/j1/" + std::to_string(i));
  EXPECT_EQ(worker->UnretiredRequests(), 1u);  // the last one

  auto later = MakeBus(domain, "orchestrator");
  Inbox<GuidanceRequest> heard_later;
  later->Subscribe(heard_later.Handler());
  ASSERT_TRUE(later->Start().ok());
  ASSERT_TRUE(heard_later.WaitFor(1, 10.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // nothing else comes
  ASSERT_EQ(heard_later.Items().size(), 1u);
  EXPECT_EQ(heard_later.Items()[0].request_id, "r1/j1/" + std::to_string(kRequests - 1));
}

TEST(TransportTest, MalformedSamplesAreDroppedAndCounted) {
  const uint32_t domain = TestDomain();
  auto a = MakeBus(domain, "orchestrator");
  auto b = MakeBus(domain, "r2");
  Inbox<ActionReport> reports;  // keeps 32 samples per robot: none is overwritten unread
  a->Subscribe(reports.Handler());
  ASSERT_TRUE(a->Start().ok());
  ASSERT_TRUE(b->Start().ok());
  ASSERT_TRUE(b->WaitForReaders(Topic::kActionReport, 1, 10.0));
  ActionReport no_job;  // no job id
  ASSERT_TRUE(b->Publish(no_job).ok());
  ActionReport long_id;
  long_id.header.robot_id = std::string(300, 'r');  // longer than any robot id may be
  long_id.job_id = "job-1";
  ASSERT_TRUE(b->Publish(long_id).ok());
  ActionReport good;
  good.job_id = "job-1";
  good.action_json = "{}";
  ASSERT_TRUE(b->Publish(good).ok());
  ASSERT_TRUE(reports.WaitFor(1));
  // The 300-character robot id is another instance of the keyed topic, which DDS may hand over
  // after the good sample; and counters move after the handler: wait (bounded) for them.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (std::chrono::steady_clock::now() < deadline &&
         (a->stats().malformed < 2 || a->stats().delivered < 1)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(reports.Items().size(), 1u);
  EXPECT_EQ(reports.Items().front().job_id, "job-1");
  EXPECT_EQ(a->stats().malformed, 2u);
  EXPECT_EQ(a->stats().delivered, 1u);
}

// Sequence numbers are held per robot and per writer (idl/message_checks.h SequenceFilter): two
// writers speaking for one robot - a restarted worker beside its old process, or a forger on an
// unsecured domain - are each heard in their own order, and neither silences the other
// (ForgedWriterTest tries one far ahead).
TEST(TransportTest, TwoWritersForOneRobotAreEachHeardAndNeitherMakesTheOtherStale) {
  const uint32_t domain = TestDomain();
  auto reader = MakeBus(domain, "orchestrator");
  // `older` started first, so its sequence numbers are lower than any of `newer`'s.
  auto older = MakeBus(domain, "r3");
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  auto newer = MakeBus(domain, "r3");
  Inbox<ActionReport> reports;
  reader->Subscribe(reports.Handler());
  ASSERT_TRUE(reader->Start().ok());
  ASSERT_TRUE(older->Start().ok());
  ASSERT_TRUE(newer->Start().ok());
  ASSERT_TRUE(newer->WaitForReaders(Topic::kActionReport, 1, 10.0));
  ASSERT_TRUE(older->WaitForReaders(Topic::kActionReport, 1, 10.0));
  ActionReport m;
  m.job_id = "from-newer";
  ASSERT_TRUE(newer->Publish(m).ok());
  ASSERT_TRUE(reports.WaitFor(1));
  m.job_id = "from-older";
  ASSERT_TRUE(older->Publish(m).ok());  // lower than the last seen for r3, but its own stream
  ASSERT_TRUE(reports.WaitFor(2));
  m.job_id = "newer-again";
  ASSERT_TRUE(newer->Publish(m).ok());
  ASSERT_TRUE(reports.WaitFor(3));
  std::vector<std::string> jobs;
  for (const auto& r : reports.Items()) jobs.push_back(r.job_id);
  EXPECT_EQ(jobs, (std::vector<std::string>{"from-newer", "from-older", "newer-again"}));
  EXPECT_EQ(reader->stats().stale, 0u);
}

TEST(TransportTest, ASampleNamingAnotherRobotIsRefusedAndEachSideWritesOnlyItsTopics) {
  const uint32_t domain = TestDomain();
  auto orchestrator = MakeBus(domain, "orchestrator");
  auto r2 = MakeBus(domain, "r2");
  Inbox<ActionReport> reports;
  orchestrator->Subscribe(reports.Handler());
  ASSERT_TRUE(orchestrator->Start().ok());
  ASSERT_TRUE(r2->Start().ok());
  ASSERT_TRUE(r2->WaitForReaders(Topic::kActionReport, 1, 10.0));
  ActionReport posing;  // r2's writer is in partition robots/r2: it does not speak for r1
  posing.header.robot_id = "r1";
  posing.job_id = "forged";
  ASSERT_TRUE(r2->Publish(posing).ok());
  ActionReport own;
  own.job_id = "own";
  ASSERT_TRUE(r2->Publish(own).ok());
  ASSERT_TRUE(reports.WaitFor(1));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (orchestrator->stats().misattributed < 1 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(orchestrator->stats().misattributed, 1u);
  ASSERT_EQ(reports.Items().size(), 1u);
  EXPECT_EQ(reports.Items()[0].job_id, "own");
  // Each role has writers for its own topics only.
  EXPECT_FALSE(r2->Publish(GuidanceAnswer{}).ok());
  EXPECT_FALSE(orchestrator->Publish(RobotStatus{}).ok());
  EXPECT_EQ(orchestrator->MatchedReaders(Topic::kRobotStatus), 0);
}

TEST(TransportTest, ARobotIdThatIsAPartitionPatternCannotJoin) {
  DdsOptions options;
  options.domain_id = TestDomain();
  for (const char* id : {"r*", "r?", "r[1]", "r\\1"}) {
    auto bus = DdsBus::Create(options, WireRole::kRobot, id);
    EXPECT_FALSE(bus.ok()) << id;
  }
}

TEST(TransportTest, AKilledWorkerIsNoticedWithinTwoSeconds) {
  const uint32_t domain = TestDomain();
  auto orchestrator = MakeBus(domain, "orchestrator");
  Inbox<WorkerAnnouncement> hellos;
  std::mutex mutex;
  std::condition_variable lost_cv;
  std::vector<std::string> lost;
  orchestrator->Subscribe(hellos.Handler());
  orchestrator->OnWorkerLost([&](const std::string& id) {
    std::lock_guard<std::mutex> lock(mutex);
    lost.push_back(id);
    lost_cv.notify_all();
  });
  ASSERT_TRUE(orchestrator->Start().ok());

  const std::string domain_arg = std::to_string(domain);
  char* args[] = {const_cast<char*>(GUIDEFLEET_BUS_PEER), const_cast<char*>("peer-9"),
                  const_cast<char*>(domain_arg.c_str()), nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, GUIDEFLEET_BUS_PEER, nullptr, nullptr, args, environ), 0);
  ASSERT_TRUE(hellos.WaitFor(1, 10.0));
  EXPECT_EQ(hellos.Items().front().header.robot_id, "peer-9");
  EXPECT_EQ(hellos.Items().front().pid, pid);

  const auto killed_at = std::chrono::steady_clock::now();
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  waitpid(pid, nullptr, 0);
  std::unique_lock<std::mutex> lock(mutex);
  ASSERT_TRUE(lost_cv.wait_for(lock, std::chrono::seconds(5), [&] { return !lost.empty(); }));
  const double noticed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - killed_at).count();
  EXPECT_EQ(lost.front(), "peer-9");
  EXPECT_LT(noticed_s, 2.0);
  std::printf("killed worker noticed after %.3f s\n", noticed_s);
}

}  // namespace
}  // namespace gf::idl

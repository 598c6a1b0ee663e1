// Robots behind one DDS participant (idl/dds_robot_group.h), over real Cyclone DDS on loopback:
// each is a robot of its own to the orchestrator (its announcement, its partition, its samples),
// hears only what is addressed to it, cannot speak for another robot of its group, and leaves
// alone when its bus goes.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include <idl/dds_bus.h>
#include <idl/dds_robot_group.h>

#include "../support/dds_domain.h"
#include "../support/inbox.h"

namespace gf::idl {
namespace {

using gf::testing::Inbox;

TEST(RobotGroupTest, RobotsSharingAParticipantAreEachARobotOfTheirOwn) {
  DdsOptions options;
  options.domain_id = gf::testing::ExclusiveDomain();
  auto made = DdsBus::Create(options, WireRole::kOrchestrator, "orchestrator");
  ASSERT_TRUE(made.ok()) << made.message();
  std::unique_ptr<Bus> orchestrator = std::move(made).value();
  Inbox<WorkerAnnouncement> hellos;
  Inbox<RobotStatus> statuses;
  std::mutex lost_mutex;
  std::condition_variable lost_changed;
  std::set<std::string> lost;
  orchestrator->Subscribe(hellos.Handler());
  orchestrator->Subscribe(statuses.Handler());
  orchestrator->OnWorkerLost([&](const std::string& id) {
    std::lock_guard<std::mutex> lock(lost_mutex);
    lost.insert(id);
    lost_changed.notify_all();
  });
  ASSERT_TRUE(orchestrator->Start().ok());

  auto group = CreateRobotGroup(options, {"r1", "r2", "r3"});
  ASSERT_TRUE(group.ok()) << group.message();
  ASSERT_EQ(group->size(), 3u);
  std::vector<std::unique_ptr<Bus>>& robots = *group;
  Inbox<GuidanceAnswer> answers[3];
  Inbox<JobCancel> cancels[3];
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(robots[i]->sender_id(), "r" + std::to_string(i + 1));
    robots[i]->Subscribe(answers[i].Handler());
    robots[i]->Subscribe(cancels[i].Handler());
    robots[i]->Subscribe([](const PoseSample&) {});  // not a robot's to read: ignored
    ASSERT_TRUE(robots[i]->Start().ok());
  }
  ASSERT_TRUE(robots[2]->WaitForReaders(Topic::kWorkerAnnouncement, 1, 10.0));
  for (auto& robot : robots) ASSERT_TRUE(robot->Publish(WorkerAnnouncement{}).ok());
  ASSERT_TRUE(hellos.WaitFor(3, 10.0));
  std::set<std::string> announced;
  for (const auto& h : hellos.Items()) announced.insert(h.header.robot_id);
  EXPECT_EQ(announced, (std::set<std::string>{"r1", "r2", "r3"}));

  // r2's writers are in robots/r2: a status naming r3 is refused, its own is heard.
  RobotStatus posing;
  posing.header.robot_id = "r3";
  ASSERT_TRUE(robots[1]->Publish(posing).ok());
  ASSERT_TRUE(robots[1]->Publish(RobotStatus{}).ok());
  ASSERT_TRUE(statuses.WaitFor(1, 10.0));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (orchestrator->stats().misattributed < 1 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(orchestrator->stats().misattributed, 1u);
  ASSERT_EQ(statuses.Items().size(), 1u);
  EXPECT_EQ(statuses.Items()[0].header.robot_id, "r2");

  // What the orchestrator addresses to one robot reaches that robot only.
  GuidanceAnswer to_r3;
  to_r3.header.robot_id = "r3";
  to_r3.request_id = "r3/j3/1";
  to_r3.reach = true;
  JobCancel to_r1;
  to_r1.header.robot_id = "r1";
  to_r1.job_id = "j1";
  to_r1.reason = "test";
  ASSERT_TRUE(orchestrator->WaitForReaders(Topic::kGuidanceAnswer, 1, 10.0));
  ASSERT_TRUE(orchestrator->Publish(to_r3).ok());
  ASSERT_TRUE(orchestrator->Publish(to_r1).ok());
  ASSERT_TRUE(answers[2].WaitFor(1));
  ASSERT_TRUE(cancels[0].WaitFor(1));
  EXPECT_EQ(answers[2].Items()[0].request_id, "r3/j3/1");
  EXPECT_EQ(cancels[0].Items()[0].job_id, "j1");
  EXPECT_TRUE(answers[0].Items().empty());
  EXPECT_TRUE(answers[1].Items().empty());
  EXPECT_TRUE(cancels[1].Items().empty());
  EXPECT_TRUE(cancels[2].Items().empty());
  // One reader for the group, not one per robot.
  EXPECT_EQ(orchestrator->MatchedReaders(Topic::kGuidanceAnswer), 1);

  // r1 leaves, alone (it was the group's first robot); the others stay.
  robots[0].reset();
  {
    std::unique_lock<std::mutex> lock(lost_mutex);
    ASSERT_TRUE(
        lost_changed.wait_for(lock, std::chrono::seconds(5), [&] { return !lost.empty(); }));
    EXPECT_EQ(lost, std::set<std::string>{"r1"});
  }
  ASSERT_TRUE(robots[1]->Publish(RobotStatus{}).ok());
  ASSERT_TRUE(statuses.WaitFor(2, 10.0));
  {
    std::lock_guard<std::mutex> lock(lost_mutex);
    EXPECT_EQ(lost, std::set<std::string>{"r1"});
  }
}

TEST(RobotGroupTest, AGroupNeedsRobotsEachNamedOnce) {
  DdsOptions options;
  options.domain_id = gf::testing::ExclusiveDomain();
  EXPECT_FALSE(CreateRobotGroup(options, {}).ok());
  EXPECT_FALSE(CreateRobotGroup(options, {"r1", "r1"}).ok());
  const auto bad = CreateRobotGroup(options, {"r1", "r*"});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("cannot be a robot id"), std::string::npos) << bad.message();
}

}  // namespace
}  // namespace gf::idl

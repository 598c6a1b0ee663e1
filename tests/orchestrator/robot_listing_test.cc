#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <orchestrator/robot_listing.h>

namespace gf::orchestrator {
namespace {

using ::testing::ElementsAre;

WorkerInfo Robot(const std::string& id, core::RobotState state, bool alive = true,
                 const std::string& fault = "") {
  WorkerInfo w;
  w.robot_id = id;
  w.state = state;
  w.alive = alive;
  w.fault = fault;
  return w;
}

std::vector<std::string> Ids(const std::vector<WorkerInfo>& workers,
                             const std::vector<size_t>& listed) {
  std::vector<std::string> ids;
  for (size_t i : listed) ids.push_back(workers[i].robot_id);
  return ids;
}

const std::vector<WorkerInfo> kFleet = {
    Robot("r10", core::RobotState::kPlanning),
    Robot("r2", core::RobotState::kWaiting),
    Robot("r3", core::RobotState::kPaused, true, "motion capture stale"),
    Robot("r1", core::RobotState::kIdle, false),
    Robot("r11", core::RobotState::kSpeculating),
    Robot("r4", core::RobotState::kExecuting),
};

TEST(RobotListingTest, FaultsFirstThenLostThenWaitingThenTheRestEachInNaturalOrder) {
  EXPECT_THAT(Ids(kFleet, Listing(kFleet, {})), ElementsAre("r3", "r1", "r2", "r11", "r4", "r10"));
}

TEST(RobotListingTest, FiltersByWhatTheRobotsDoAndByAPieceOfTheirId) {
  RobotQuery q;
  q.show = RobotShow::kWaiting;
  EXPECT_THAT(Ids(kFleet, Listing(kFleet, q)), ElementsAre("r2", "r11"));
  q.show = RobotShow::kFaulted;
  EXPECT_THAT(Ids(kFleet, Listing(kFleet, q)), ElementsAre("r3"));
  q.show = RobotShow::kLost;
  EXPECT_THAT(Ids(kFleet, Listing(kFleet, q)), ElementsAre("r1"));
  q.show = RobotShow::kAll;
  q.id_contains = "r1";
  EXPECT_THAT(Ids(kFleet, Listing(kFleet, q)), ElementsAre("r1", "r11", "r10"));
}

TEST(RobotListingTest, TheSummaryCountsTheAliveByStateAndTheLostApart) {
  const FleetSummary s = Summarize(kFleet);
  EXPECT_EQ(s.robots, 6u);
  EXPECT_EQ(s.lost, 1u);
  EXPECT_EQ(s.faulted, 1u);
  EXPECT_EQ(s.waiting, 2u);
  EXPECT_EQ(s.by_state.at(core::RobotState::kPlanning), 1u);
  EXPECT_EQ(s.by_state.at(core::RobotState::kPaused), 1u);
  EXPECT_EQ(s.by_state.count(core::RobotState::kIdle), 0u);  // r1 is lost, not idle
}

}  // namespace
}  // namespace gf::orchestrator

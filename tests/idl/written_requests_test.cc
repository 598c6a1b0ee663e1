// WrittenRequests: the slots that key a robot's request instances on the wire
// (idl/written_requests.h): free while a request is unretired, taken round-robin, bounded.
#include <set>
#include <string>

#include <gtest/gtest.h>

#include <idl/written_requests.h>

namespace gf::idl {
namespace {

constexpr unsigned kRequestTopic = 4;
constexpr unsigned kWithdrawalTopic = 6;

TEST(WrittenRequestsTest, ARequestKeepsItsSlotOnEveryTopicUntilItIsRetired) {
  WrittenRequests w;
  const uint16_t slot = w.Add("r1/j/1", "r1", kRequestTopic);
  EXPECT_EQ(w.Add("r1/j/1", "r1", kWithdrawalTopic), slot);
  const Written taken = w.Take("r1/j/1");
  EXPECT_EQ(taken.topics, (1u << kRequestTopic) | (1u << kWithdrawalTopic));
  EXPECT_EQ(taken.robot_id, "r1");
  EXPECT_EQ(taken.slot, slot);
  EXPECT_EQ(w.Take("r1/j/1").topics, 0u);  // retired already
  EXPECT_EQ(w.size(), 0u);
}

TEST(WrittenRequestsTest, SlotsGoRoundSoThatAFreedOneComesBackOnlyAfterARound) {
  WrittenRequests w;
  EXPECT_EQ(w.Add("a", "r1", kRequestTopic), 0);
  EXPECT_EQ(w.Add("b", "r1", kRequestTopic), 1);
  (void)w.Take("a");
  // Slot 0 is free, but the round goes on: a reader may not have taken what it held yet.
  EXPECT_EQ(w.Add("c", "r1", kRequestTopic), 2);
  for (int i = 3; i < WrittenRequests::kSlots; ++i) {
    EXPECT_EQ(w.Add("x" + std::to_string(i), "r1", kRequestTopic), i);
    (void)w.Take("x" + std::to_string(i));
  }
  EXPECT_EQ(w.Add("d", "r1", kRequestTopic), 0);  // the round is over: slot 0 again
  EXPECT_EQ(w.Add("e", "r1", kRequestTopic), 3);  // 1 and 2 are still taken
}

TEST(WrittenRequestsTest, EachRobotHasSlotsOfItsOwn) {
  WrittenRequests w;
  EXPECT_EQ(w.Add("r1/1", "r1", kRequestTopic), 0);
  EXPECT_EQ(w.Add("r2/1", "r2", kRequestTopic), 0);
  const auto taken = w.TakeFor("r1");
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0].first, "r1/1");
  EXPECT_EQ(taken[0].second.slot, 0);
  EXPECT_EQ(w.size(), 1u);
}

TEST(WrittenRequestsTest, TheKeysStayBoundedHoweverManyRequestsARobotMakes) {
  WrittenRequests w;
  std::set<uint16_t> slots;
  for (int i = 0; i < 10000; ++i) {
    const std::string current = "r1/" + std::to_string(i);
    slots.insert(w.Add(current, "r1", kRequestTopic));
    if (i % 3 == 2) {  // three open at a time, then all retired
      for (int k = i - 2; k <= i; ++k) (void)w.Take("r1/" + std::to_string(k));
    }
  }
  EXPECT_EQ(slots.size(), static_cast<size_t>(WrittenRequests::kSlots));
}

TEST(WrittenRequestsTest, MoreOpenRequestsThanSlotsGetSlotsAboveTheRound) {
  WrittenRequests w;
  for (int i = 0; i < WrittenRequests::kSlots; ++i)
    (void)w.Add(std::to_string(i), "r1", kRequestTopic);
  EXPECT_EQ(w.Add("over-1", "r1", kRequestTopic), WrittenRequests::kSlots);
  EXPECT_EQ(w.Add("over-2", "r1", kRequestTopic), WrittenRequests::kSlots + 1);
  (void)w.Take("over-1");
  EXPECT_EQ(w.Add("over-3", "r1", kRequestTopic), WrittenRequests::kSlots);  // the lowest above
}

}  // namespace
}  // namespace gf::idl

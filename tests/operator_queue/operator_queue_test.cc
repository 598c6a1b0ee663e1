#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <operator_queue/operator_queue.h>

namespace gf::operator_queue {
namespace {

constexpr int64_t kSecond = 1'000'000'000;

Request Make(const std::string& id, const std::string& robot, int64_t at) {
  Request r;
  r.request_id = id;
  r.robot_id = robot;
  r.created_ns = at;
  return r;
}

TEST(OperatorQueueTest, OldestPendingRequestIsServedFirstTiesById) {
  OperatorQueue q;
  ASSERT_TRUE(q.Add(Make("b", "r2", 5)).ok());
  ASSERT_TRUE(q.Add(Make("c", "r3", 2)).ok());
  ASSERT_TRUE(q.Add(Make("a", "r1", 5)).ok());
  const auto pending = q.Pending(10);
  ASSERT_EQ(pending.size(), 3u);
  EXPECT_EQ(pending[0].request_id, "c");
  EXPECT_EQ(pending[1].request_id, "a");
  EXPECT_EQ(pending[2].request_id, "b");
  EXPECT_FALSE(q.Add(Make("a", "r1", 9)).ok());  // the same id twice
}

TEST(OperatorQueueTest, ClaimThenAnswerOnceOnly) {
  OperatorQueue q;
  ASSERT_TRUE(q.Add(Make("a", "r1", 0)).ok());
  ASSERT_TRUE(q.Claim("a", "op1", 1).ok());
  EXPECT_FALSE(q.Head(2).has_value());  // a claimed request is no longer pending
  const auto other = q.Claim("a", "op2", 2);
  ASSERT_FALSE(other.ok());
  EXPECT_THAT(other.message(), ::testing::HasSubstr("being answered by op1"));
  EXPECT_FALSE(q.Answer("a", "op2", 3).ok());
  ASSERT_TRUE(q.Answer("a", "op1", 3).ok());
  const auto twice = q.Answer("a", "op1", 4);
  ASSERT_FALSE(twice.ok());
  EXPECT_THAT(twice.message(), ::testing::HasSubstr("already answered"));
  EXPECT_EQ(q.open(), 0u);
}

TEST(OperatorQueueTest, AClaimWithoutAnAnswerGoesBackToTheQueue) {
  OperatorQueue q(10 * kSecond);
  ASSERT_TRUE(q.Add(Make("a", "r1", 0)).ok());
  ASSERT_TRUE(q.Claim("a", "op1", kSecond).ok());
  EXPECT_FALSE(q.Head(5 * kSecond).has_value());
  const auto head = q.Head(11 * kSecond);
  ASSERT_TRUE(head.has_value());
  EXPECT_EQ(head->request_id, "a");
  EXPECT_TRUE(q.Claim("a", "op2", 12 * kSecond).ok());
  EXPECT_FALSE(q.Answer("a", "op1", 13 * kSecond).ok());  // op1's claim expired
  EXPECT_TRUE(q.Answer("a", "op2", 13 * kSecond).ok());
}

TEST(OperatorQueueTest, WithdrawnRequestsLeaveEveryViewWithTheirReason) {
  OperatorQueue q;
  ASSERT_TRUE(q.Add(Make("a", "r1", 0)).ok());
  ASSERT_TRUE(q.Add(Make("b", "r1", 1)).ok());
  ASSERT_TRUE(q.Add(Make("c", "r2", 2)).ok());
  ASSERT_TRUE(q.Claim("b", "op1", 3).ok());
  EXPECT_EQ(q.WithdrawRobot("r1", "worker lost"), (std::vector<std::string>{"a", "b"}));
  ASSERT_EQ(q.Pending(4).size(), 1u);
  const auto late = q.Answer("b", "op1", 5);
  ASSERT_FALSE(late.ok());
  EXPECT_THAT(late.message(), ::testing::HasSubstr("withdrawn: worker lost"));
  EXPECT_FALSE(q.Withdraw("zzz", "?"));
  ASSERT_TRUE(q.Claim("c", "op1", 6).ok());
  ASSERT_TRUE(q.Answer("c", "op1", 7).ok());
  EXPECT_FALSE(q.Withdraw("c", "too late"));  // answered requests stay answered
}

}  // namespace
}  // namespace gf::operator_queue

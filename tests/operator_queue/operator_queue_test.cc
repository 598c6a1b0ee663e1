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

std::vector<std::string> Ids(const std::vector<Request>& requests) {
  std::vector<std::string> ids;
  for (const Request& r : requests) ids.push_back(r.request_id);
  return ids;
}

QueueOptions ClaimTimeout(int64_t ns) {
  QueueOptions o;
  o.claim_timeout_ns = ns;
  return o;
}

TEST(OperatorQueueTest, RefusesARequestIdSeenBefore) {
  OperatorQueue q;
  ASSERT_TRUE(q.Add(Make("a", "r1", 5)).ok());
  const auto again = q.Add(Make("a", "r1", 9));
  ASSERT_FALSE(again.ok());
  EXPECT_THAT(again.message(), ::testing::HasSubstr("already queued"));
  EXPECT_FALSE(q.Add(Make("", "r1", 9)).ok());
}

TEST(OperatorQueueTest, ClaimThenAnswerOnceOnly) {
  OperatorQueue q;
  ASSERT_TRUE(q.Add(Make("a", "r1", 0)).ok());
  ASSERT_TRUE(q.Claim("a", "op1", 1).ok());
  EXPECT_FALSE(q.Head(2).has_value());  // a claimed request is no longer claimable
  EXPECT_EQ(Ids(q.Open(2)), std::vector<std::string>{"a"});  // but still open
  const auto other = q.Claim("a", "op2", 2);
  ASSERT_FALSE(other.ok());
  EXPECT_THAT(other.message(), ::testing::HasSubstr("being answered by op1"));
  EXPECT_FALSE(q.Answer("a", "op2", 3).ok());
  ASSERT_TRUE(q.Answer("a", "op1", 3).ok());
  const auto twice = q.Answer("a", "op1", 4);
  ASSERT_FALSE(twice.ok());
  EXPECT_THAT(twice.message(), ::testing::HasSubstr("already answered"));
  EXPECT_FALSE(q.Claim("a", "op2", 5).ok());
  EXPECT_EQ(q.open(), 0u);
}

TEST(OperatorQueueTest, AnsweringNeedsAClaim) {
  OperatorQueue q;
  ASSERT_TRUE(q.Add(Make("a", "r1", 0)).ok());
  const auto unclaimed = q.Answer("a", "op1", 1);
  ASSERT_FALSE(unclaimed.ok());
  EXPECT_THAT(unclaimed.message(), ::testing::HasSubstr("not claimed"));
  EXPECT_FALSE(q.Answer("zzz", "op1", 1).ok());
}

TEST(OperatorQueueTest, ClaimingAgainRenewsTheClaim) {
  OperatorQueue q(ClaimTimeout(10 * kSecond));
  ASSERT_TRUE(q.Add(Make("a", "r1", 0)).ok());
  ASSERT_TRUE(q.Claim("a", "op1", 0).ok());
  ASSERT_TRUE(q.Claim("a", "op1", 8 * kSecond).ok());
  EXPECT_FALSE(q.Head(15 * kSecond).has_value());  // renewed at 8 s: lapses at 18 s
  const auto answered = q.Answer("a", "op1", 17 * kSecond);
  ASSERT_TRUE(answered.ok());
  EXPECT_EQ(answered->claimed_ns, 0);  // the operator's time runs from the first claim
  EXPECT_EQ(answered->renewed_ns, 8 * kSecond);
}

TEST(OperatorQueueTest, AClaimWithoutAnAnswerGoesBackToTheQueue) {
  OperatorQueue q(ClaimTimeout(10 * kSecond));
  ASSERT_TRUE(q.Add(Make("a", "r1", 0)).ok());
  ASSERT_TRUE(q.Claim("a", "op1", kSecond).ok());
  EXPECT_FALSE(q.Head(5 * kSecond).has_value());
  const auto head = q.Head(11 * kSecond);
  ASSERT_TRUE(head.has_value());
  EXPECT_EQ(head->request_id, "a");
  EXPECT_TRUE(q.Claim("a", "op2", 12 * kSecond).ok());
  const auto late = q.Answer("a", "op1", 13 * kSecond);  // op1's claim lapsed
  ASSERT_FALSE(late.ok());
  EXPECT_THAT(late.message(), ::testing::HasSubstr("being answered by op2"));
  EXPECT_TRUE(q.Answer("a", "op2", 13 * kSecond).ok());
}

TEST(OperatorQueueTest, ALapsedClaimThatIsAnsweredExactlyAtTheTimeoutIsRefused) {
  OperatorQueue q(ClaimTimeout(10 * kSecond));
  ASSERT_TRUE(q.Add(Make("a", "r1", 0)).ok());
  ASSERT_TRUE(q.Claim("a", "op1", 0).ok());
  EXPECT_FALSE(q.Answer("a", "op1", 10 * kSecond).ok());
  EXPECT_TRUE(q.Head(10 * kSecond).has_value());
}

TEST(OperatorQueueTest, WithdrawnRequestsLeaveEveryViewWithTheirReason) {
  OperatorQueue q;
  ASSERT_TRUE(q.Add(Make("a", "r1", 0)).ok());
  ASSERT_TRUE(q.Add(Make("b", "r1", 1)).ok());
  ASSERT_TRUE(q.Add(Make("c", "r2", 2)).ok());
  ASSERT_TRUE(q.Claim("b", "op1", 3).ok());
  EXPECT_EQ(q.WithdrawRobot("r1", "worker lost", 4), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(Ids(q.Open(4)), std::vector<std::string>{"c"});
  const auto late = q.Answer("b", "op1", 5);
  ASSERT_FALSE(late.ok());
  EXPECT_THAT(late.message(), ::testing::HasSubstr("withdrawn: worker lost"));
  const auto claim = q.Claim("a", "op2", 5);
  ASSERT_FALSE(claim.ok());
  EXPECT_THAT(claim.message(), ::testing::HasSubstr("withdrawn: worker lost"));
  EXPECT_EQ(q.Find("a")->state, RequestState::kWithdrawn);
  EXPECT_EQ(q.Find("a")->end_reason, "worker lost");
  EXPECT_FALSE(q.IsOpen("a"));
  EXPECT_FALSE(q.IsOpen("b"));
  EXPECT_TRUE(q.IsOpen("c"));
  EXPECT_FALSE(q.IsOpen("zzz"));
  EXPECT_FALSE(q.Withdraw("zzz", "?", 6));
  EXPECT_FALSE(q.Withdraw("a", "twice", 6));
  ASSERT_TRUE(q.Claim("c", "op1", 6).ok());
  EXPECT_TRUE(q.IsOpen("c"));  // claimed is open
  ASSERT_TRUE(q.Answer("c", "op1", 7).ok());
  EXPECT_FALSE(q.IsOpen("c"));
  EXPECT_FALSE(q.Withdraw("c", "too late", 8));  // answered requests stay answered
  EXPECT_EQ(q.Find("c")->state, RequestState::kAnswered);
}

TEST(OperatorQueueTest, RequestsPastTheRobotsDeadlineExpire) {
  OperatorQueue q;
  Request a = Make("a", "r1", 0);
  a.deadline_ns = 30 * kSecond;
  Request b = Make("b", "r2", 0);  // CPU budget: no deadline
  ASSERT_TRUE(q.Add(a).ok());
  ASSERT_TRUE(q.Add(b).ok());
  ASSERT_TRUE(q.Claim("a", "op1", 10 * kSecond).ok());
  EXPECT_TRUE(q.TakeExpired().empty());
  EXPECT_EQ(Ids(q.Open(30 * kSecond)), std::vector<std::string>{"b"});
  EXPECT_FALSE(q.IsOpen("a"));
  EXPECT_EQ(q.TakeExpired(), std::vector<std::string>{"a"});
  EXPECT_TRUE(q.TakeExpired().empty());  // reported once
  const auto late = q.Answer("a", "op1", 31 * kSecond);
  ASSERT_FALSE(late.ok());
  EXPECT_THAT(late.message(), ::testing::HasSubstr("expired: the robot's time ran out"));
  EXPECT_FALSE(q.Withdraw("a", "job finished", 32 * kSecond));  // it already ended
}

TEST(OperatorQueueTest, RecentlyClosedRequestsTellViewsWhyTheyLeftThenAreForgotten) {
  OperatorQueue q;
  ASSERT_TRUE(q.Add(Make("a", "r1", 0)).ok());
  ASSERT_TRUE(q.Add(Make("b", "r2", 0)).ok());
  ASSERT_TRUE(q.Add(Make("c", "r3", 0)).ok());
  ASSERT_TRUE(q.Claim("a", "op1", kSecond).ok());
  ASSERT_TRUE(q.Answer("a", "op1", 2 * kSecond).ok());
  ASSERT_TRUE(q.Withdraw("b", "worker lost", 3 * kSecond));
  const auto closed = q.RecentlyClosed(4 * kSecond, 10 * kSecond);
  ASSERT_EQ(closed.size(), 2u);
  EXPECT_EQ(closed[0].request_id, "b");  // the latest first
  EXPECT_EQ(closed[0].end_reason, "worker lost");
  EXPECT_EQ(closed[1].state, RequestState::kAnswered);
  EXPECT_EQ(closed[1].end_reason, "answered by op1");
  EXPECT_EQ(q.RecentlyClosed(12'500'000'000, 10 * kSecond).size(), 1u);
  // Long after, closed requests are forgotten; open ones stay.
  const int64_t later = 3 * kSecond + OperatorQueue::kKeepClosed_ns + 1;
  EXPECT_EQ(q.Open(later).size(), 1u);
  EXPECT_FALSE(q.Find("a").has_value());
  EXPECT_FALSE(q.Find("b").has_value());
  EXPECT_TRUE(q.Find("c").has_value());
}

TEST(OperatorQueueTest, ShownRequestsStayClaimableAndRememberWhenTheyWereFirstShown) {
  OperatorQueue q;
  ASSERT_TRUE(q.Add(Make("a", "r1", 0)).ok());
  EXPECT_TRUE(q.MarkShown("a", 5));
  EXPECT_FALSE(q.MarkShown("a", 6));
  EXPECT_FALSE(q.MarkShown("zzz", 6));
  EXPECT_EQ(q.Find("a")->state, RequestState::kShown);
  EXPECT_EQ(q.Find("a")->shown_ns, 5);
  ASSERT_TRUE(q.Head(7).has_value());
  EXPECT_TRUE(q.Claim("a", "op1", 7).ok());
}

TEST(OperatorQueueTest, LaterSendsARequestBehindTheOthersUntilItIsClaimedAgain) {
  OperatorQueue q;
  ASSERT_TRUE(q.Add(Make("a", "r1", 0)).ok());
  ASSERT_TRUE(q.Add(Make("b", "r2", 1)).ok());
  ASSERT_TRUE(q.Add(Make("c", "r3", 2)).ok());
  ASSERT_TRUE(q.Claim("a", "op1", 3).ok());
  ASSERT_TRUE(q.Defer("a", "op1", 4).ok());
  EXPECT_EQ(Ids(q.Claimable(5)), (std::vector<std::string>{"b", "c", "a"}));
  ASSERT_TRUE(q.Defer("b", "op2", 5).ok());  // skipping an unclaimed request
  EXPECT_EQ(Ids(q.Claimable(6)), (std::vector<std::string>{"c", "a", "b"}));
  ASSERT_TRUE(q.Claim("a", "op1", 7).ok());
  EXPECT_FALSE(q.Find("a")->deferred);
  ASSERT_TRUE(q.Claim("c", "op2", 8).ok());
  const auto theirs = q.Defer("c", "op1", 9);
  ASSERT_FALSE(theirs.ok());
  EXPECT_THAT(theirs.message(), ::testing::HasSubstr("being answered by op2"));
}

// Giving a request back (an operator called away) puts it back where the policy has it, not behind
// the others; only its holder can give it back.
TEST(OperatorQueueTest, AGivenBackRequestKeepsItsPlace) {
  OperatorQueue q;
  ASSERT_TRUE(q.Add(Make("a", "r1", 0)).ok());
  ASSERT_TRUE(q.Add(Make("b", "r2", 1)).ok());
  ASSERT_TRUE(q.Claim("a", "op1", 3).ok());
  EXPECT_EQ(Ids(q.Claimable(4)), (std::vector<std::string>{"b"}));
  const auto theirs = q.GiveBack("a", "op2", 4);
  ASSERT_FALSE(theirs.ok());
  EXPECT_THAT(theirs.message(), ::testing::HasSubstr("being answered by op1"));
  ASSERT_TRUE(q.GiveBack("a", "op1", 5).ok());
  EXPECT_EQ(Ids(q.Claimable(6)), (std::vector<std::string>{"a", "b"}));
  EXPECT_FALSE(q.Find("a")->deferred);
  EXPECT_EQ(q.Find("a")->state, RequestState::kPending);
  EXPECT_TRUE(q.Claim("a", "op2", 7).ok());  // anyone may take it now
}

// Every claim that ends without an answer is kept for the record with how long it was held and
// why; an answered claim is not, and a claim renewed by its holder is one claim.
TEST(OperatorQueueTest, ClaimsThatEndUnansweredAreKeptWithTheirTimeAndWhy) {
  OperatorQueue q(ClaimTimeout(10 * kSecond));
  for (const char* id : {"a", "b", "c", "d", "e"}) ASSERT_TRUE(q.Add(Make(id, "r1", 0)).ok());
  ASSERT_TRUE(q.Claim("a", "op1", 1 * kSecond).ok());
  ASSERT_TRUE(q.GiveBack("a", "op1", 3 * kSecond).ok());
  ASSERT_TRUE(q.Claim("b", "op1", 4 * kSecond).ok());
  ASSERT_TRUE(q.Claim("b", "op1", 5 * kSecond).ok());  // renewed
  ASSERT_TRUE(q.Defer("b", "op1", 6 * kSecond).ok());
  ASSERT_TRUE(q.Claim("c", "op2", 6 * kSecond).ok());
  ASSERT_TRUE(q.Withdraw("c", "solved on its own", 8 * kSecond));
  ASSERT_TRUE(q.Claim("d", "op2", 8 * kSecond).ok());
  ASSERT_TRUE(q.Answer("d", "op2", 9 * kSecond).ok());
  ASSERT_TRUE(q.Claim("e", "op1", 9 * kSecond).ok());
  q.Head(19 * kSecond);                                        // e's claim lapses
  ASSERT_TRUE(q.Withdraw("a", "job finished", 20 * kSecond));  // unclaimed: no claim ends
  const std::vector<UnansweredClaim> claims = q.TakeUnansweredClaims();
  ASSERT_EQ(claims.size(), 4u);
  auto expect = [](const UnansweredClaim& c, const char* id, const char* op, int64_t from,
                   int64_t to, const char* why) {
    EXPECT_EQ(c.request_id, id);
    EXPECT_EQ(c.operator_id, op);
    EXPECT_EQ(c.claimed_ns, from);
    EXPECT_EQ(c.released_ns, to);
    EXPECT_EQ(c.why, why);
  };
  expect(claims[0], "a", "op1", 1 * kSecond, 3 * kSecond, "given_back");
  expect(claims[1], "b", "op1", 4 * kSecond, 6 * kSecond, "deferred");
  expect(claims[2], "c", "op2", 6 * kSecond, 8 * kSecond, "withdrawn");
  expect(claims[3], "e", "op1", 9 * kSecond, 19 * kSecond, "lapsed");
  EXPECT_TRUE(q.TakeUnansweredClaims().empty());  // taken once
}

// Two operators racing for the head: whatever the interleaving, each request is answered once,
// and by the operator holding the claim.
TEST(OperatorQueueTest, TwoOperatorsRacingNeverAnswerTheSameRequestTwice) {
  OperatorQueue q(ClaimTimeout(3));
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(q.Add(Make("r" + std::to_string(100 + i), "x", i)).ok());
  std::map<std::string, int> answers;
  int64_t now = 100;
  // op1 claims and answers late every third time (its claim lapses); op2 takes over.
  for (int step = 0; q.open() > 0 && step < 1000; ++step, ++now) {
    for (const std::string op : {"op1", "op2"}) {
      const auto head = q.Head(now);
      if (!head) continue;
      if (!q.Claim(head->request_id, op, now).ok()) continue;
      const int64_t answer_at = (op == "op1" && step % 3 == 0) ? now + 5 : now;
      if (q.Answer(head->request_id, op, answer_at).ok()) ++answers[head->request_id];
      now = std::max(now, answer_at);
    }
  }
  EXPECT_EQ(answers.size(), 50u);
  for (const auto& [id, n] : answers) EXPECT_EQ(n, 1) << id;
}

TEST(OperatorQueueTest, ThePolicyCanBeSwitchedWhileRequestsWait) {
  OperatorQueue q;
  Request a = Make("a", "r1", 0);
  a.time_left_s = 200;
  Request b = Make("b", "r2", 1);
  b.time_left_s = 50;
  ASSERT_TRUE(q.Add(a).ok());
  ASSERT_TRUE(q.Add(b).ok());
  EXPECT_EQ(q.Head(2)->request_id, "a");
  q.SetPolicy(Policy::kLeastSlack);
  EXPECT_EQ(q.policy(), Policy::kLeastSlack);
  EXPECT_EQ(q.Head(2)->request_id, "b");
  q.SetPolicy(Policy::kFifo);
  EXPECT_EQ(q.Head(2)->request_id, "a");
}

TEST(OperatorQueueTest, ShortestServiceLearnsEachRobotsAnsweringTime) {
  QueueOptions options;
  options.policy = Policy::kShortestService;
  OperatorQueue q(options);
  // r1's requests took 8 s, r2's 2 s.
  int64_t t = 0;
  for (const auto& [robot, took] : {std::pair{"r1", 8}, std::pair{"r2", 2}}) {
    const std::string id = std::string("old-") + robot;
    ASSERT_TRUE(q.Add(Make(id, robot, t)).ok());
    ASSERT_TRUE(q.Claim(id, "op", t).ok());
    t += took * kSecond;
    ASSERT_TRUE(q.Answer(id, "op", t).ok());
  }
  ASSERT_TRUE(q.Add(Make("a", "r1", t)).ok());
  ASSERT_TRUE(q.Add(Make("b", "r2", t + 1)).ok());
  ASSERT_TRUE(q.Add(Make("c", "r3", t + 2)).ok());  // not served yet: the mean, 5 s
  EXPECT_EQ(Ids(q.Claimable(t + 3)), (std::vector<std::string>{"b", "c", "a"}));
}

}  // namespace
}  // namespace gf::operator_queue

namespace gf::operator_queue {
namespace {

// A display of a long queue sees its counts and only the part it asks for.
TEST(OperatorQueueViewTest, CountsEverythingAndSelectsABoundedPartInServiceOrder) {
  OperatorQueue q;
  for (int i = 0; i < 100; ++i) {
    Request r = Make("q" + std::to_string(100 + i), "r" + std::to_string(i), i * kSecond);
    r.ahead = i % 10 == 0;
    ASSERT_TRUE(q.Add(r).ok());
  }
  // Operators hold five of the first requests; one of the others was put off.
  const int64_t t = 290 * kSecond;
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(q.Claim("q" + std::to_string(101 + i), "op", t).ok());
  ASSERT_TRUE(q.Claim("q150", "op2", t).ok());
  ASSERT_TRUE(q.Defer("q150", "op2", t + 1).ok());
  ASSERT_TRUE(q.Answer("q101", "op", t + 2).ok());
  QueueQuery query;
  query.head = 3;
  query.claimed = 2;
  query.closed = 5;
  query.arrived_since = 98;  // q198 and q199 came after
  query.include = "q190";
  const QueueView v = q.View(300 * kSecond, query);
  EXPECT_EQ(v.counts.open, 99u);
  EXPECT_EQ(v.counts.claimed, 4u);
  EXPECT_EQ(v.counts.claimable, 95u);
  EXPECT_EQ(v.counts.deferred, 1u);
  EXPECT_EQ(v.counts.ahead, 10u);  // q100, q110, ..., q190
  // fifo: look-aheads go after the others, so q100 (ahead) is not the head.
  EXPECT_THAT(Ids(v.requests),
              ::testing::ElementsAre("q102", "q103", "q106", "q107", "q108", "q190"));
  EXPECT_THAT(v.arrived, ::testing::ElementsAre("q198", "q199"));
  ASSERT_EQ(v.closed.size(), 1u);
  EXPECT_EQ(v.closed[0].request_id, "q101");
  // Every request the named operators hold comes too, beyond the first `claimed`.
  ASSERT_TRUE(q.Claim("q180", "alice", t + 3).ok());
  query.claimed = 1;
  query.claimed_by = {"alice"};
  query.include.clear();
  EXPECT_THAT(Ids(q.View(300 * kSecond, query).requests),
              ::testing::ElementsAre("q102", "q106", "q107", "q108", "q180"));
}

}  // namespace
}  // namespace gf::operator_queue

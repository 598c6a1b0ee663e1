#include <gtest/gtest.h>

#include <operator_queue/policy.h>

namespace gf::operator_queue {
namespace {

constexpr int64_t kSecond = 1'000'000'000;

Request Make(const std::string& id, const std::string& robot, int64_t at_s, double time_left_s,
             bool wall_deadline = true) {
  Request r;
  r.request_id = id;
  r.robot_id = robot;
  r.created_ns = at_s * kSecond;
  r.time_left_s = time_left_s;
  if (wall_deadline) r.deadline_ns = r.created_ns + static_cast<int64_t>(time_left_s * 1e9);
  return r;
}

std::vector<std::string> Ordered(Policy policy, const PolicyContext& c,
                                 std::vector<Request> requests) {
  Order(policy, c, requests);
  std::vector<std::string> ids;
  for (const Request& r : requests) ids.push_back(r.request_id);
  return ids;
}

using Ids = std::vector<std::string>;

TEST(PolicyTest, NamesRoundTrip) {
  for (Policy p :
       {Policy::kFifo, Policy::kLeastSlack, Policy::kShortestService, Policy::kRobotRoundRobin}) {
    EXPECT_EQ(ParsePolicy(PolicyName(p)), p);
  }
  EXPECT_FALSE(ParsePolicy("lifo").has_value());
  EXPECT_EQ(PolicyNames(), "fifo, least-slack, shortest-service, robot-rr");
}

TEST(PolicyTest, FifoServesTheOldestFirstTiesById) {
  const PolicyContext c{};
  EXPECT_EQ(Ordered(Policy::kFifo, c,
                    {Make("b", "r2", 5, 100), Make("c", "r3", 2, 100), Make("a", "r1", 5, 100)}),
            (Ids{"c", "a", "b"}));
}

TEST(PolicyTest, LeastSlackServesTheRobotWithLeastTimeLeftNow) {
  PolicyContext c;
  c.now_ns = 100 * kSecond;
  // At 100 s: a has 250 - 100 = 150 s left; b 60 s; c (CPU budget, no deadline) 80 s; d = b's
  // slack, tie broken by age.
  EXPECT_EQ(Ordered(Policy::kLeastSlack, c,
                    {Make("a", "r1", 0, 250), Make("b", "r2", 40, 120),
                     Make("c", "r3", 10, 80, false), Make("d", "r4", 30, 130)}),
            (Ids{"d", "b", "c", "a"}));
}

TEST(PolicyTest, ShortestServiceUsesEachRobotsExpectedTimeAndTheDefaultForNewRobots) {
  PolicyContext c;
  const std::map<std::string, double> expected{{"r1", 9.0}, {"r2", 3.0}};
  c.expected_service_s = &expected;
  c.default_service_s = 5.0;
  EXPECT_EQ(Ordered(Policy::kShortestService, c,
                    {Make("a", "r1", 0, 100), Make("b", "r2", 1, 100), Make("c", "r3", 2, 100),
                     Make("d", "r4", 1, 100), Make("e", "r2", 0, 100)}),
            (Ids{"e", "b", "d", "c", "a"}));
}

TEST(PolicyTest, RobotRoundRobinTakesOneRequestPerRobotPerRoundAfterTheLastServed) {
  PolicyContext c;
  c.last_served_robot = "r2";
  EXPECT_EQ(Ordered(Policy::kRobotRoundRobin, c,
                    {Make("a1", "r1", 0, 100), Make("a2", "r1", 1, 100), Make("a3", "r1", 2, 100),
                     Make("b1", "r2", 3, 100), Make("c1", "r3", 4, 100), Make("c2", "r3", 5, 100)}),
            (Ids{"c1", "a1", "b1", "c2", "a2", "a3"}));
  c.last_served_robot.clear();  // nobody served yet: robot id order
  EXPECT_EQ(Ordered(Policy::kRobotRoundRobin, c,
                    {Make("c1", "r3", 0, 100), Make("a1", "r1", 1, 100), Make("b1", "r2", 2, 100)}),
            (Ids{"a1", "b1", "c1"}));
}

TEST(PolicyTest, DeferredRequestsComeLastInEveryPolicy) {
  for (Policy p :
       {Policy::kFifo, Policy::kLeastSlack, Policy::kShortestService, Policy::kRobotRoundRobin}) {
    Request a = Make("a", "r1", 0, 10);
    a.deferred = true;
    EXPECT_EQ(Ordered(p, PolicyContext{}, {a, Make("b", "r2", 1, 100), Make("c", "r3", 2, 100)}),
              (Ids{"b", "c", "a"}))
        << PolicyName(p);
  }
}

TEST(PolicyTest, LookAheadsComeAfterWaitingRobotsAndBeforeDeferredOnes) {
  // a is oldest but a look-ahead; b waits; c was deferred; d is a newer look-ahead.
  Request a = Make("a", "r1", 1, 100), b = Make("b", "r2", 2, 100), c = Make("c", "r3", 3, 100),
          d = Make("d", "r4", 4, 100);
  a.ahead = true;
  d.ahead = true;
  c.deferred = true;
  for (Policy p :
       {Policy::kFifo, Policy::kLeastSlack, Policy::kShortestService, Policy::kRobotRoundRobin}) {
    PolicyContext context;
    context.now_ns = 10 * kSecond;
    EXPECT_EQ(Ordered(p, context, {d, c, b, a}), (Ids{"b", "a", "d", "c"})) << PolicyName(p);
  }
}

// A request that replaces its robot's look-ahead is as old as the look-ahead it replaces.
TEST(PolicyTest, AReplacementTakesThePlaceOfTheLookAheadItReplaces) {
  Request a = Make("a", "r1", 5, 100), b = Make("b", "r2", 3, 100);
  EXPECT_EQ(Ordered(Policy::kFifo, PolicyContext{}, {a, b}), (Ids{"b", "a"}));
  a.replaced_created_ns = 1 * kSecond;
  EXPECT_EQ(a.place_ns(), 1 * kSecond);
  EXPECT_EQ(Ordered(Policy::kFifo, PolicyContext{}, {a, b}), (Ids{"a", "b"}));
}

TEST(PolicyTest, OrdersAreTheSameWhateverTheInputOrder) {
  std::vector<Request> requests = {Make("a", "r1", 0, 50), Make("b", "r2", 0, 50),
                                   Make("c", "r1", 0, 50), Make("d", "r3", 0, 50)};
  for (Policy p :
       {Policy::kFifo, Policy::kLeastSlack, Policy::kShortestService, Policy::kRobotRoundRobin}) {
    const Ids first = Ordered(p, PolicyContext{}, requests);
    std::vector<Request> reversed(requests.rbegin(), requests.rend());
    EXPECT_EQ(Ordered(p, PolicyContext{}, reversed), first) << PolicyName(p);
  }
}

TEST(PolicyTest, FirstIsTheHeadOfTheOrderWithoutSortingEverything) {
  std::vector<Request> requests;
  for (int i = 0; i < 40; ++i) {
    Request r = Make("q" + std::to_string(i), "r" + std::to_string(i % 7), (i * 13) % 17,
                     5.0 + (i * 7) % 11);
    r.deferred = i % 9 == 4;
    r.ahead = i % 5 == 1;
    requests.push_back(r);
  }
  const std::map<std::string, double> expected{{"r1", 9.0}, {"r2", 3.0}, {"r5", 1.0}};
  PolicyContext c;
  c.now_ns = 3 * kSecond;
  c.expected_service_s = &expected;
  c.default_service_s = 5.0;
  c.last_served_robot = "r3";
  for (Policy p :
       {Policy::kFifo, Policy::kLeastSlack, Policy::kShortestService, Policy::kRobotRoundRobin}) {
    std::vector<const Request*> pointers;
    for (const Request& r : requests) pointers.push_back(&r);
    const Request* first = First(p, c, pointers);
    ASSERT_NE(first, nullptr);
    EXPECT_EQ(first->request_id, Ordered(p, c, requests).front()) << PolicyName(p);
  }
  EXPECT_EQ(First(Policy::kFifo, c, {}), nullptr);
}

}  // namespace
}  // namespace gf::operator_queue

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <terminal/page_view.h>

namespace gf::terminal {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

TEST(PageViewTest, ReadsWhatAPageAsksToSeeWithDefaultsForWhatItLeavesOut) {
  auto q = ParseRobotQuery(json::parse(R"({"op": "view", "show": "faulted", "robot": "lab-2/r",
                                           "first": 48, "count": 12})"));
  ASSERT_TRUE(q.ok()) << q.message();
  EXPECT_EQ(q->show, orchestrator::RobotShow::kFaulted);
  EXPECT_EQ(q->id_contains, "lab-2/r");
  EXPECT_EQ(q->first, 48u);
  EXPECT_EQ(q->count, 12u);
  auto d = ParseRobotQuery(json::parse(R"({"op": "view"})"));
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->show, orchestrator::RobotShow::kAll);
  EXPECT_EQ(d->count, 24u);
  EXPECT_TRUE(IsViewMessage(json::parse(R"({"op": "view"})")));
  EXPECT_FALSE(IsViewMessage(json::parse(R"({"op": "claim"})")));
  EXPECT_FALSE(IsViewMessage(json::parse("[1]")));
}

TEST(PageViewTest, RefusesWhatNoPageShouldAskWithTheReason) {
  auto refused = [](const char* text) {
    auto q = ParseRobotQuery(json::parse(text));
    EXPECT_FALSE(q.ok()) << text;
    return q.ok() ? std::string() : q.message();
  };
  EXPECT_THAT(refused(R"({"show": "everything"})"), HasSubstr("all, waiting, faulted, lost"));
  EXPECT_THAT(refused(R"({"show": 3})"), HasSubstr("show must be"));
  EXPECT_THAT(refused(R"({"count": 5000})"), HasSubstr("from 0 to 200"));
  EXPECT_THAT(refused(R"({"count": -1})"), HasSubstr("count must be"));
  EXPECT_THAT(refused(R"({"first": 1.5})"), HasSubstr("first must be"));
  EXPECT_THAT(refused(R"({"robot": "<script>"})"), HasSubstr("letters, digits"));
  EXPECT_THAT(refused(R"({"robot": 7})"), HasSubstr("piece of a robot id"));
  EXPECT_THAT(refused(("{\"robot\": \"" + std::string(65, 'r') + "\"}").c_str()),
              HasSubstr("at most 64"));
  EXPECT_THAT(refused("[]"), HasSubstr("JSON object"));
}

}  // namespace
}  // namespace gf::terminal

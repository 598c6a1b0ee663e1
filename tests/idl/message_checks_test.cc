// What a received wire message must satisfy before any handler sees it (idl/message_checks.h).
#include <string>

#include <gtest/gtest.h>

#include <idl/message_checks.h>

namespace gf::idl {
namespace {

TEST(MessageChecksTest, Utf8IsCheckedStrictly) {
  EXPECT_TRUE(ValidUtf8(""));
  EXPECT_TRUE(ValidUtf8("r1"));
  EXPECT_TRUE(ValidUtf8("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\xa4\x96"));  // é, €, a robot
  EXPECT_FALSE(ValidUtf8("r\xff"));                                     // never in UTF-8
  EXPECT_FALSE(ValidUtf8("\xc3"));                                      // cut short
  EXPECT_FALSE(ValidUtf8("\x80"));                                      // a continuation first
  EXPECT_FALSE(ValidUtf8("\xc0\xaf"));                                  // an overlong '/'
  EXPECT_FALSE(ValidUtf8("\xe0\x80\xaf"));                              // overlong, 3 bytes
  EXPECT_FALSE(ValidUtf8("\xed\xa0\x80"));                              // a UTF-16 surrogate
  EXPECT_FALSE(ValidUtf8("\xf4\x90\x80\x80"));                          // above U+10FFFF
}

TEST(MessageChecksTest, IdsAndTextsMustBeValidUtf8AndIdsBounded) {
  WorkerAnnouncement hello;
  hello.header = {"r1", 1, 5};
  EXPECT_TRUE(WellFormed(hello));
  hello.header.robot_id = "r\xff";
  EXPECT_FALSE(WellFormed(hello));
  hello.header.robot_id = std::string(kMaxIdLength + 1, 'r');
  EXPECT_FALSE(WellFormed(hello));
  hello.header.robot_id = "r1";
  hello.backend = "sim\xc3";
  EXPECT_FALSE(WellFormed(hello));
  hello.backend = "sim";
  hello.header.seq = 0;  // every sample has a sequence number
  EXPECT_FALSE(WellFormed(hello));

  RobotStatus status;
  status.header = {"r1", 1, 5};
  EXPECT_TRUE(WellFormed(status));
  status.fault = "motion capture \xff stale";
  EXPECT_FALSE(WellFormed(status));

  GuidanceAnswer answer;
  answer.header = {"r1", 1, 5};
  answer.request_id = "r1/j1/1";
  EXPECT_FALSE(WellFormed(answer));  // neither a reach nor an object
  answer.reach = true;
  EXPECT_TRUE(WellFormed(answer));
  answer.operator_id = "\xe2\x82";
  EXPECT_FALSE(WellFormed(answer));
}

TEST(MessageChecksTest, SequenceNumbersMustGrowPerSender) {
  SequenceFilter filter;
  EXPECT_TRUE(filter.Accept("r1", 5));
  EXPECT_FALSE(filter.Accept("r1", 5));
  EXPECT_FALSE(filter.Accept("r1", 4));
  EXPECT_TRUE(filter.Accept("r2", 1));
  EXPECT_TRUE(filter.Accept("r1", 6));
}

}  // namespace
}  // namespace gf::idl

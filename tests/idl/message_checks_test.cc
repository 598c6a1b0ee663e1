// What a received wire message must satisfy before any handler sees it (idl/message_checks.h).
#include <cstdint>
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

// Every text on the wire reaches every page: each is bounded, and optional ids are ids when set.
TEST(MessageChecksTest, TextsAreBoundedAndOptionalIdsAreIdsWhenSet) {
  const std::string longest(kMaxTextLength, 'x');
  const std::string too_long(kMaxTextLength + 1, 'x');
  WorkerAnnouncement hello;
  hello.header = {"r1", 1, 5};
  hello.version = longest;
  EXPECT_TRUE(WellFormed(hello));
  hello.version = too_long;
  EXPECT_FALSE(WellFormed(hello));

  RobotStatus status;
  status.header = {"r1", 1, 5};
  status.phase = too_long;
  EXPECT_FALSE(WellFormed(status));
  status.phase = "push";
  status.job_id = "j1\n[info] forged line";
  EXPECT_FALSE(WellFormed(status));  // a job id is an id
  status.job_id = std::string(kMaxIdLength + 1, 'j');
  EXPECT_FALSE(WellFormed(status));
  status.job_id = "";  // idle: no job
  EXPECT_TRUE(WellFormed(status));

  RequestWithdrawal withdrawal;
  withdrawal.header = {"r1", 1, 5};
  withdrawal.request_id = "r1/j1/1";
  withdrawal.reason = longest;
  EXPECT_TRUE(WellFormed(withdrawal));
  withdrawal.reason = too_long;
  EXPECT_FALSE(WellFormed(withdrawal));

  GuidanceAnswer answer;
  answer.header = {"orchestrator", 1, 5};
  answer.request_id = "r1/j1/1";
  answer.object = "o4";
  EXPECT_TRUE(WellFormed(answer));
  answer.operator_id = "ana\x1b[2J";
  EXPECT_FALSE(WellFormed(answer));  // an operator id is an id
  answer.operator_id = "ana";
  answer.object = too_long;
  EXPECT_FALSE(WellFormed(answer));

  // What a sender builds from many parts is clipped to fit, on a character's boundary.
  const std::string names = "motion capture stale for caf\xc3\xa9 " + std::string(2000, 'o');
  const std::string clipped = Clipped(names);
  EXPECT_LE(clipped.size(), kMaxTextLength);
  EXPECT_TRUE(clipped.ends_with("..."));
  status.fault = clipped;
  EXPECT_TRUE(WellFormed(status));
  EXPECT_EQ(Clipped("abc\xc3\xa9"
                    "def",
                    7),
            "abc...");  // not half of the \xc3\xa9
  EXPECT_EQ(Clipped("short"), "short");

  PoseSample pose;
  pose.header = {"r1", 1, 5};
  pose.objects_xy.assign(2 * kMaxPoseObjects, 1.0);
  EXPECT_TRUE(WellFormed(pose));
  pose.objects_xy.assign(2 * kMaxPoseObjects + 2, 1.0);
  EXPECT_FALSE(WellFormed(pose));
}

TEST(MessageChecksTest, SequenceNumbersMustGrowPerSender) {
  SequenceFilter filter;
  const uint64_t now = 1'800'000'000'000'000;  // microseconds since the epoch
  EXPECT_EQ(filter.Check("r1", 5, now, now), SequenceCheck::kAccepted);
  EXPECT_EQ(filter.Check("r1", 5, now, now), SequenceCheck::kStale);
  EXPECT_EQ(filter.Check("r1", 4, now, now), SequenceCheck::kStale);
  EXPECT_EQ(filter.Check("r2", 1, now, now), SequenceCheck::kAccepted);
  EXPECT_EQ(filter.Check("r1", 6, now, now), SequenceCheck::kAccepted);
}

// A forged UINT64_MAX once made every later sample of its robot stale.
TEST(MessageChecksTest, ASequenceNumberFarAheadIsRefusedAndDoesNotPoisonTheSender) {
  SequenceFilter filter;
  const uint64_t now = 1'800'000'000'000'000;
  EXPECT_EQ(filter.Check("r1", now, now, now), SequenceCheck::kAccepted);
  EXPECT_EQ(filter.Check("r1", UINT64_MAX, now, now), SequenceCheck::kTooFarAhead);
  EXPECT_EQ(filter.Check("r1", UINT64_MAX, UINT64_MAX, now), SequenceCheck::kTooFarAhead);
  EXPECT_EQ(filter.Check("r1", now + kMaxSequenceLeadUs + 1, now, now),
            SequenceCheck::kTooFarAhead);
  EXPECT_EQ(filter.Check("r1", now + 1, now, now), SequenceCheck::kAccepted);
  // A first sample claiming a clock a day off is refused, and so is its sequence number.
  EXPECT_EQ(filter.Check("r8", UINT64_MAX, UINT64_MAX, now), SequenceCheck::kTooFarAhead);
  EXPECT_EQ(filter.Check("r8", now, now + 25 * 3600 * 1'000'000ull, now),
            SequenceCheck::kTooFarAhead);
  EXPECT_FALSE(filter.ClockOffsetUs("r8").has_value());
  EXPECT_EQ(filter.Check("r8", now, now, now), SequenceCheck::kAccepted);
}

// Without DDS Security anyone can write as r1 (a writer in its partition): a sample of such a
// writer 9 minutes ahead, within the lead, once made r1's real samples stale for 9 minutes. Held
// per writer, it spoils only its own stream.
TEST(MessageChecksTest, AWriterFarAheadSpoilsOnlyItsOwnStream) {
  SequenceFilter filter;
  const uint64_t now = 1'800'000'000'000'000;
  const uint64_t minute = 60ull * 1'000'000;
  const uint64_t real = 11, forger = 12;
  EXPECT_EQ(filter.Check("r1", real, now, now, now), SequenceCheck::kAccepted);
  EXPECT_EQ(filter.Check("r1", forger, now + 9 * minute, now, now), SequenceCheck::kAccepted);
  EXPECT_EQ(filter.Check("r1", forger, now + 1, now, now), SequenceCheck::kStale);
  for (uint64_t k = 1; k <= 5; ++k)
    EXPECT_EQ(filter.Check("r1", real, now + k, now, now + k), SequenceCheck::kAccepted);
  // A writer whose stamps claim a clock 23 hours ahead is held to that clock, and only it is.
  const uint64_t hours23 = 23 * 60 * minute, forger2 = 13;
  EXPECT_EQ(filter.Check("r1", forger2, now + hours23, now + hours23, now),
            SequenceCheck::kAccepted);
  EXPECT_EQ(filter.ClockOffsetUs("r1", forger2), static_cast<int64_t>(hours23));
  EXPECT_EQ(filter.ClockOffsetUs("r1", real), 0);
  EXPECT_EQ(filter.Check("r1", real, now + 20 * minute, now, now), SequenceCheck::kTooFarAhead);
  EXPECT_EQ(filter.Check("r1", real, now + 6, now, now + 6), SequenceCheck::kAccepted);
}

// A robot's writers are bounded: a new one beyond kMaxWritersPerRobot replaces the one heard least
// recently, which is heard again as new.
TEST(MessageChecksTest, ARobotsWritersAreBoundedAndTheOneHeardLeastRecentlyGoes) {
  SequenceFilter filter;
  const uint64_t now = 1'800'000'000'000'000;
  for (uint64_t w = 1; w <= kMaxWritersPerRobot; ++w)
    EXPECT_EQ(filter.Check("r1", w, now + 10, now, now), SequenceCheck::kAccepted);
  EXPECT_EQ(filter.Check("r1", 1, now + 11, now, now), SequenceCheck::kAccepted);  // 2 is oldest
  EXPECT_EQ(filter.Check("r1", 99, now + 10, now, now), SequenceCheck::kAccepted);
  EXPECT_FALSE(filter.ClockOffsetUs("r1", 2).has_value());
  EXPECT_TRUE(filter.ClockOffsetUs("r1", 1).has_value());
  EXPECT_EQ(filter.Check("r1", 1, now + 11, now, now), SequenceCheck::kStale);
  EXPECT_EQ(filter.Check("r1", 2, now + 10, now, now), SequenceCheck::kAccepted);  // new again
}

// Hosts whose clocks disagree by hours are heard: the filter measures each sender's offset from
// what it accepts, and holds its later samples to that clock.
TEST(MessageChecksTest, SendersWhoseClocksAreHoursApartAreHeardAndStillHeldToTheirClock) {
  SequenceFilter filter;
  const uint64_t now = 1'800'000'000'000'000;
  const uint64_t hour = 3600ull * 1'000'000;
  // Its clock two hours ahead: sequence numbers (its start time) two hours ahead of ours.
  EXPECT_EQ(filter.Check("ahead", now + 2 * hour, now + 2 * hour, now), SequenceCheck::kAccepted);
  EXPECT_EQ(filter.ClockOffsetUs("ahead"), static_cast<int64_t>(2 * hour));
  EXPECT_EQ(filter.Check("ahead", now + 2 * hour + 1, now + 2 * hour, now + 10),
            SequenceCheck::kAccepted);
  // It restarts an hour later: a new start time, still on its clock.
  EXPECT_EQ(filter.Check("ahead", now + 3 * hour, now + 3 * hour, now + hour),
            SequenceCheck::kAccepted);
  // But not more than the lead beyond where its clock should be.
  EXPECT_EQ(
      filter.Check("ahead", now + 3 * hour + kMaxSequenceLeadUs + hour, now + 4 * hour, now + hour),
      SequenceCheck::kTooFarAhead);
  // Its clock three hours behind: heard, and held to our clock (it is never ahead of it).
  EXPECT_EQ(filter.Check("behind", now - 3 * hour, now - 3 * hour, now), SequenceCheck::kAccepted);
  EXPECT_EQ(filter.ClockOffsetUs("behind"), -static_cast<int64_t>(3 * hour));
  EXPECT_EQ(filter.Check("behind", now - 3 * hour + 5, now - 3 * hour, now),
            SequenceCheck::kAccepted);
  EXPECT_EQ(filter.Check("behind", now + kMaxSequenceLeadUs + 1, now - 3 * hour, now),
            SequenceCheck::kTooFarAhead);
}

// The first sample a receiver sees of a sender is often one its writer kept (an assignment from an
// hour ago): its stamp is old, which must not hold the sender's later samples, or a restarted
// sender's, to an hour ago.
TEST(MessageChecksTest, AnOldFirstSampleDoesNotHoldTheSenderToThePast) {
  SequenceFilter filter;
  const uint64_t now = 1'800'000'000'000'000;
  const uint64_t hour = 3600ull * 1'000'000;
  EXPECT_EQ(filter.Check("orchestrator", now - 2 * hour, now - hour, now),
            SequenceCheck::kAccepted);
  // The orchestrator restarts now: its sequence numbers start from now.
  EXPECT_EQ(filter.Check("orchestrator", now + 5, now + 5, now + 10), SequenceCheck::kAccepted);
  // A sender an hour ahead whose first sample here was kept for 30 minutes: its next samples,
  // fresh, raise the measure; a restart of it is then heard too.
  EXPECT_EQ(filter.Check("ahead", now + hour - hour / 2, now + hour / 2, now),
            SequenceCheck::kAccepted);
  EXPECT_EQ(filter.Check("ahead", now + hour - hour / 2 + 1, now + hour, now),
            SequenceCheck::kAccepted);
  EXPECT_EQ(filter.Check("ahead", now + hour + 10, now + hour + 10, now + 10),
            SequenceCheck::kAccepted);
}

// A newline or an escape sequence in an id would forge lines in logs and terminals.
TEST(MessageChecksTest, IdsHoldNoControlCharactersAndLogsShowWhatAnyTextHeld) {
  RobotStatus status{};
  status.header.seq = 1;
  for (const char* bad : {"r1\n[info] worker r9 joined", "r1\x1b[2J", "r\x7f", "r\t1"}) {
    status.header.robot_id = bad;
    EXPECT_FALSE(WellFormed(status)) << Printable(bad);
  }
  status.header.robot_id = "r-1.b_2 \xc3\xa9";  // spaces and non-ASCII letters are fine
  EXPECT_TRUE(WellFormed(status));
  EXPECT_EQ(Printable("r\xff\n\\ok"), "r\\xff\\x0a\\x5cok");
  EXPECT_EQ(Printable(std::string(100, 'a'), 10), std::string(10, 'a') + "...");
  EXPECT_EQ(Printable("abc", 3), "abc");
}

TEST(MessageChecksTest, JsonDocumentsAreBoundedInDepthAndSize) {
  EXPECT_TRUE(JsonShapeOk(""));
  EXPECT_TRUE(JsonShapeOk(R"({"objects": [{"name": "o1", "x": [1, 2]}]})"));
  const std::string deep_ok = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_TRUE(JsonShapeOk(deep_ok));
  EXPECT_FALSE(JsonShapeOk("[" + deep_ok + "]"));
  EXPECT_FALSE(JsonShapeOk(std::string(200'000, '[')));  // once a crash of the snapshot's dump
  // Brackets inside strings, escaped quotes included, do not count.
  const std::string in_string = "{\"a\": \"" + std::string(100, '[') + "\\\" " + "\"}";
  EXPECT_TRUE(JsonShapeOk(in_string));
  EXPECT_FALSE(JsonShapeOk(std::string(kMaxJsonBytes + 1, ' ')));

  ActionReport report;
  report.header = {"r1", 1, 1};
  report.job_id = "job-1";
  report.action_json = std::string(1000, '[');
  EXPECT_FALSE(WellFormed(report));
  report.action_json = "{}";
  EXPECT_TRUE(WellFormed(report));
  GuidanceRequest request;
  request.header = {"r1", 1, 1};
  request.request_id = "r1-1";
  request.observation_json = std::string(1000, '{');
  EXPECT_FALSE(WellFormed(request));
  JobResult result;
  result.header = {"r1", 1, 1};
  result.job_id = "job-1";
  result.result_json = "{\"a\":" + std::string(100, '[') + "}";
  EXPECT_FALSE(WellFormed(result));
}

TEST(MessageChecksTest, MadeUpSendersCannotGrowTheFilterWithoutBound) {
  SequenceFilter filter;
  for (size_t i = 0; i < kMaxSenders; ++i) {
    ASSERT_EQ(filter.Check("fake-" + std::to_string(i), 1, 1000, 1000), SequenceCheck::kAccepted);
  }
  EXPECT_EQ(filter.Check("one-more", 1, 1000, 1000), SequenceCheck::kTooManySenders);
  EXPECT_EQ(filter.Check("fake-0", 2, 1000, 1000), SequenceCheck::kAccepted);  // known ones go on
}

}  // namespace
}  // namespace gf::idl

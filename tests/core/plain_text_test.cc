// The one rule for plain names and the one JSON depth count (core/plain_text.h).
#include <string>

#include <gtest/gtest.h>

#include <core/plain_text.h>

namespace gf::core {
namespace {

TEST(PlainTextTest, APlainNameIsRefusedNotAlteredWhenItHoldsAnythingElse) {
  EXPECT_TRUE(IsPlainName("ana-2_b.c", 40, false));
  EXPECT_TRUE(IsPlainName("r1/job/3", 64, true));
  EXPECT_FALSE(IsPlainName("r1/job/3", 64, false));  // no slash where names are file names
  EXPECT_FALSE(IsPlainName("a b", 40, true));
  EXPECT_FALSE(IsPlainName("caf\xc3\xa9", 40, true));
  EXPECT_FALSE(IsPlainName("", 40, true));
  EXPECT_TRUE(IsPlainName(std::string(40, 'a'), 40, false));
  EXPECT_FALSE(IsPlainName(std::string(41, 'a'), 40, false));
}

TEST(PlainTextTest, ControlCharactersAreFoundAndOtherTextIsNot) {
  EXPECT_FALSE(HasControlCharacter(""));
  EXPECT_FALSE(HasControlCharacter("r-1.b_2 caf\xc3\xa9/3"));
  for (const char* bad : {"r1\n[info]", "r1\x1b[2J", "r\x7f", "r\t1", "a\rb"})
    EXPECT_TRUE(HasControlCharacter(bad)) << bad;
}

TEST(PlainTextTest, JsonDepthCountsOutsideStringsAndStopsPastTheLimit) {
  EXPECT_EQ(JsonNestingDepth("", 8), 0);
  EXPECT_EQ(JsonNestingDepth(R"({"a": [1, {"b": []}]})", 8), 4);
  EXPECT_EQ(JsonNestingDepth(R"({"a": "[[[[\"[[["})", 8), 1);  // brackets in strings, escapes
  EXPECT_EQ(JsonNestingDepth("]]]][", 8), 1);                  // closers first count as nothing
  EXPECT_EQ(JsonNestingDepth(std::string(200'000, '['), 64), 65);
}

TEST(PlainTextTest, AnyIdTravelsInAQueryAndArrivesAsItWas) {
  const std::string id = "r-1.b_2 caf\xc3\xa9/cond one/r0/g0/0-s1/3";
  const std::string encoded = PercentEncoded(id);
  EXPECT_EQ(encoded.find(' '), std::string::npos);
  EXPECT_EQ(encoded.find('/'), std::string::npos);
  EXPECT_EQ(PercentDecoded(encoded), id);
  EXPECT_EQ(PercentDecoded("a%2Fb%2fc"), "a/b/c");
  EXPECT_EQ(PercentDecoded("100%"), "100%");  // not an escape: kept
  EXPECT_EQ(PercentDecoded("%zz%4"), "%zz%4");
}

}  // namespace
}  // namespace gf::core

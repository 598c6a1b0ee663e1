#include <gtest/gtest.h>

#include <core/natural_order.h>

namespace gf::core {
namespace {

TEST(NaturalOrderTest, ReadsNumbersAsNumbers) {
  EXPECT_TRUE(NaturalLess("r2", "r10"));
  EXPECT_FALSE(NaturalLess("r10", "r2"));
  EXPECT_TRUE(NaturalLess("r9", "r09a"));
  EXPECT_TRUE(NaturalLess("lab-2/r3", "lab-10/r1"));
  EXPECT_TRUE(NaturalLess("paper-s2", "paper-s10"));
  EXPECT_TRUE(NaturalLess("/x/hard-09.json", "/x/hard-10.json"));
  EXPECT_TRUE(NaturalLess("a", "b"));
  EXPECT_FALSE(NaturalLess("r1", "r1"));
  EXPECT_TRUE(NaturalLess("r1", "r1x"));
  // A strict weak order even between names equal up to leading zeros.
  EXPECT_NE(NaturalLess("r9", "r09"), NaturalLess("r09", "r9"));
}

}  // namespace
}  // namespace gf::core

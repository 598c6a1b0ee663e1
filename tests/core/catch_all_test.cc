// CatchAll (core/catch_all.h): what escapes a thread's step becomes a message, never terminate.
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include <core/catch_all.h>

namespace gf::core {
namespace {

TEST(CatchAllTest, WhatABodyThrowsIsReturnedAndABodyThatReturnsGivesNothing) {
  int ran = 0;
  EXPECT_FALSE(CatchAll([&] { ++ran; }).has_value());
  EXPECT_EQ(ran, 1);
  EXPECT_EQ(CatchAll([] { throw std::runtime_error("the disk is full"); }), "the disk is full");
  EXPECT_EQ(CatchAll([] { throw 42; }), "an exception that is not a std::exception");
}

// A thread's loop whose steps throw goes on with the next step, and the process lives.
TEST(CatchAllTest, AThreadWhoseStepsThrowGoesOn) {
  int failures = 0, steps = 0;
  std::thread loop([&] {
    for (int i = 0; i < 10; ++i) {
      if (CatchAll([&] {
            ++steps;
            if (i % 2 == 0) throw std::logic_error("step failed");
          })) {
        ++failures;
      }
    }
  });
  loop.join();
  EXPECT_EQ(steps, 10);
  EXPECT_EQ(failures, 5);
}

}  // namespace
}  // namespace gf::core

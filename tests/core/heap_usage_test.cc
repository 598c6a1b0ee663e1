// HeapUsage reads the real allocator: what is allocated counts as in use until it is freed. Built
// twice: on glibc's allocator (core_tests) and on jemalloc (heap_usage_jemalloc_tests).
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include <core/heap_usage.h>

namespace gf::core {
namespace {

#ifndef GF_EXPECTED_ALLOCATOR
#define GF_EXPECTED_ALLOCATOR "glibc"
#endif

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define GF_OTHER_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define GF_OTHER_ALLOCATOR 1
#endif
#endif

TEST(HeapUsageTest, WhatIsAllocatedIsInUseUntilFreed) {
#ifdef GF_OTHER_ALLOCATOR
  GTEST_SKIP() << "a sanitizer's allocator replaces glibc's, which mallinfo2 reads";
#endif
  constexpr size_t kBlocks = 8192, kBlockBytes = 4096;  // 32 MiB in blocks the arenas serve
  const HeapUsage before = ReadHeapUsage();
  EXPECT_EQ(before.allocator, GF_EXPECTED_ALLOCATOR);
  auto blocks = std::make_unique<std::vector<std::unique_ptr<char[]>>>();
  for (size_t i = 0; i < kBlocks; ++i) blocks->push_back(std::make_unique<char[]>(kBlockBytes));
  const HeapUsage held = ReadHeapUsage();
  // Within 1%: an allocator's per-thread cache may have served a few blocks it counted before.
  EXPECT_GE(held.in_use_bytes, before.in_use_bytes + kBlocks * kBlockBytes * 99 / 100);
  EXPECT_GE(held.from_system_bytes, held.in_use_bytes);
  blocks.reset();
  const HeapUsage after = ReadHeapUsage();
  EXPECT_LE(after.in_use_bytes + kBlocks * kBlockBytes / 2, held.in_use_bytes);
}

}  // namespace
}  // namespace gf::core

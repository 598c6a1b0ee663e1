// HeapUsage reads the real allocator: what is allocated counts as in use until it is freed.
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <core/heap_usage.h>

namespace gf::core {
namespace {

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
  auto blocks = std::make_unique<std::vector<std::unique_ptr<char[]>>>();
  for (size_t i = 0; i < kBlocks; ++i) blocks->push_back(std::make_unique<char[]>(kBlockBytes));
  const HeapUsage held = ReadHeapUsage();
  EXPECT_GE(held.in_use_bytes, before.in_use_bytes + kBlocks * kBlockBytes);
  EXPECT_GE(held.from_system_bytes, held.in_use_bytes);
  blocks.reset();
  const HeapUsage after = ReadHeapUsage();
  EXPECT_LE(after.in_use_bytes + kBlocks * kBlockBytes / 2, held.in_use_bytes);
}

// The process's resident anonymous memory (heap, stacks), from /proc/self/status.
size_t ResidentAnonymousBytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.starts_with("RssAnon:")) return std::stoull(line.substr(8)) * 1024;
  }
  return 0;
}

// Freed memory between blocks still in use stays resident until it is given back.
TEST(HeapUsageTest, FreedMemoryBetweenBlocksInUseIsGivenBackToTheSystem) {
#ifdef GF_OTHER_ALLOCATOR
  GTEST_SKIP() << "a sanitizer's allocator replaces glibc's, which malloc_trim trims";
#endif
  constexpr size_t kBlocks = 8192, kBlockBytes = 4096;  // 32 MiB
  std::vector<std::unique_ptr<char[]>> blocks;
  for (size_t i = 0; i < kBlocks; ++i) {
    blocks.push_back(std::make_unique<char[]>(kBlockBytes));
    std::memset(blocks.back().get(), 1, kBlockBytes);  // resident
  }
  for (size_t i = 0; i < kBlocks; ++i) {
    if (i % 16 != 15) blocks[i].reset();  // every 16th stays: nothing freed is at the heap's top
  }
  const size_t held = ResidentAnonymousBytes();
  ReturnFreedHeap();
  const size_t returned = ResidentAnonymousBytes();
  EXPECT_GE(held, returned + 16 * 1024 * 1024) << held << " -> " << returned;
}

}  // namespace
}  // namespace gf::core

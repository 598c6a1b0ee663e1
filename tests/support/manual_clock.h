// ManualClock: a core::Clock that stands still until the test moves it, for deterministic tests of
// deadlines and expiry. Thread-safe.
#pragma once

#include <atomic>
#include <cstdint>

#include <core/clock.h>

namespace gf::testing {

class ManualClock final : public core::Clock {
 public:
  explicit ManualClock(int64_t start_ns = 1'700'000'000'000'000'000) : now_ns_(start_ns) {}
  int64_t NowNs() const override { return now_ns_.load(); }
  void Advance(double seconds) { now_ns_ += static_cast<int64_t>(seconds * 1e9); }

 private:
  std::atomic<int64_t> now_ns_;
};

}  // namespace gf::testing

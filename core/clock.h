// Clocks for planning budgets. A budget runs on the wall clock or on the CPU clock of the thread
// that plans (`--budget-clock wall|cpu`): the CPU clock makes results independent of how many
// robots share a core. Stopwatch measures both at once. UnixTimeNs is the time stamps' clock (the
// wire, the database, the terminal); code whose decisions depend on it (deadlines, expiry, the
// recorded intervals) takes a Clock instead, so that tests can hold time still or move it.
#pragma once

#include <chrono>
#include <cstdint>

#include <core/enum_names.h>

namespace gf::core {

enum class BudgetClock { kWall, kCpu };
inline constexpr EnumNames<BudgetClock, 2> kBudgetClockNames{
    {{{BudgetClock::kWall, "wall"}, {BudgetClock::kCpu, "cpu"}}}};

double WallSeconds();            // monotonic, arbitrary origin; in a scale model, model seconds
void SleepUntil(double wall_s);  // until WallSeconds() reaches wall_s (returns at once if past)
// A scale model of a fleet (docs/benchmarks.md, "A core per robot"): from now on this process's
// WallSeconds() runs `slower` times slower than real time, and SleepUntil follows it (1: real
// time, the default). Call it at start, before any thread measures time. `slower` >= 1.
void SetWallTimeScale(double slower);
double WallTimeScale();
// How long `wall_s` seconds of WallSeconds() take in real time: for real waits (a condition
// variable's timeout) that stand for a duration on WallSeconds().
std::chrono::duration<double> RealDuration(double wall_s);
double ThreadCpuSeconds();  // CPU time consumed by the calling thread
int64_t UnixTimeNs();       // the system clock: nanoseconds since the Unix epoch

// The time stamps' clock, as a seam: nanoseconds since the Unix epoch. Implementations are
// thread-safe. SystemClock() reads UnixTimeNs(); tests pass a manual one.
class Clock {
 public:
  virtual ~Clock() = default;
  virtual int64_t NowNs() const = 0;
};

// The process's real clock (a static instance; never destroyed before its users).
const Clock& SystemClock();

// Model time for a scale model: `base` from `epoch_ns` on, `slower` times slower (epoch_ns +
// (base - epoch_ns) / slower). `base` must outlive it.
class ScaledClock final : public Clock {
 public:
  ScaledClock(const Clock& base, int64_t epoch_ns, double slower)
      : base_(base), epoch_ns_(epoch_ns), slower_(slower) {}
  int64_t NowNs() const override {
    return epoch_ns_ +
           static_cast<int64_t>(static_cast<double>(base_.NowNs() - epoch_ns_) / slower_);
  }

 private:
  const Clock& base_;
  int64_t epoch_ns_;
  double slower_;
};

// Started at construction. Reads are only meaningful on the thread that created it for the CPU
// clock (it is that thread's CPU time).
class Stopwatch {
 public:
  Stopwatch() : wall0_(WallSeconds()), cpu0_(ThreadCpuSeconds()) {}
  double wall_s() const { return WallSeconds() - wall0_; }
  double cpu_s() const { return ThreadCpuSeconds() - cpu0_; }
  double Elapsed(BudgetClock clock) const {
    return clock == BudgetClock::kWall ? wall_s() : cpu_s();
  }

 private:
  double wall0_;
  double cpu0_;
};

}  // namespace gf::core

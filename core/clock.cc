#include <atomic>
#include <chrono>
#include <thread>

#include <time.h>

#include <core/clock.h>

namespace gf::core {

namespace {
std::atomic<double> wall_time_scale{1.0};
}  // namespace

double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
             .count() /
         wall_time_scale.load(std::memory_order_relaxed);
}

void SleepUntil(double wall_s) {
  const double wait = wall_s - WallSeconds();
  if (wait > 0.0) std::this_thread::sleep_for(RealDuration(wait));
}

void SetWallTimeScale(double slower) { wall_time_scale = slower >= 1.0 ? slower : 1.0; }

double WallTimeScale() { return wall_time_scale.load(std::memory_order_relaxed); }

std::chrono::duration<double> RealDuration(double wall_s) {
  return std::chrono::duration<double>(wall_s * WallTimeScale());
}

int64_t UnixTimeNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

namespace {

class UnixClock final : public Clock {
 public:
  int64_t NowNs() const override { return UnixTimeNs(); }
};

}  // namespace

const Clock& SystemClock() {
  static const UnixClock clock;
  return clock;
}

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace gf::core

#include <chrono>
#include <thread>

#include <time.h>

#include <core/clock.h>

namespace gf::core {

double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void SleepUntil(double wall_s) {
  const double wait = wall_s - WallSeconds();
  if (wait > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(wait));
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

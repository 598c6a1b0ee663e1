// EventLoop: one thread that runs timed work in time order - every load robot's clock. Bus
// handlers (on DDS threads) post into it, so a robot's state is only ever touched here.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <queue>
#include <thread>
#include <vector>

namespace gf::bench {

class EventLoop {
 public:
  using Clock = std::chrono::steady_clock;

  EventLoop() : thread_([this] { Run(); }) {}
  ~EventLoop() { Quit(); }
  // Stops the thread; what is still queued never runs (posting stays harmless). Idempotent.
  void Quit() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
  }
  EventLoop(const EventLoop&) = delete;
  EventLoop& operator=(const EventLoop&) = delete;

  // Runs `work` on the loop's thread at `at` (now if past). Thread-safe.
  void At(Clock::time_point at, std::function<void()> work) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      queue_.push({at, next_++, std::move(work)});
    }
    wake_.notify_one();
  }
  void After(double seconds, std::function<void()> work) {
    At(Clock::now() +
           std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds)),
       std::move(work));
  }
  void Post(std::function<void()> work) { At(Clock::now(), std::move(work)); }

  // How late work ran behind its time, at most, since the last call (the loop keeping up).
  double TakeMaxLateS() {
    std::lock_guard<std::mutex> lock(mutex_);
    const double late = max_late_s_;
    max_late_s_ = 0.0;
    return late;
  }

 private:
  struct Timed {
    Clock::time_point at;
    uint64_t order;
    std::function<void()> work;
    bool operator>(const Timed& o) const { return at != o.at ? at > o.at : order > o.order; }
  };

  void Run() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stop_) {
      if (queue_.empty()) {
        wake_.wait(lock);
        continue;
      }
      const Clock::time_point at = queue_.top().at;
      if (Clock::now() < at) {
        wake_.wait_until(lock, at);
        continue;
      }
      Timed t = std::move(const_cast<Timed&>(queue_.top()));
      queue_.pop();
      const double late = std::chrono::duration<double>(Clock::now() - t.at).count();
      if (late > max_late_s_) max_late_s_ = late;
      lock.unlock();
      t.work();
      lock.lock();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::priority_queue<Timed, std::vector<Timed>, std::greater<>> queue_;
  uint64_t next_ = 0;
  double max_late_s_ = 0.0;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace gf::bench

// Inbox: collects what a bus handler receives, for tests; waits on a condition, never by sleeping.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <vector>

#include <idl/bus.h>

namespace gf::testing {

template <typename T>
class Inbox {
 public:
  idl::Bus::Handler<T> Handler() {
    return [this](const T& m) {
      std::lock_guard<std::mutex> lock(mutex_);
      items_.push_back(m);
      changed_.notify_all();
    };
  }
  // Whether `n` items have come within `timeout_s`.
  bool WaitFor(size_t n, double timeout_s = 5.0) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                             [&] { return items_.size() >= n; });
  }
  std::vector<T> Items() {
    std::lock_guard<std::mutex> lock(mutex_);
    return items_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<T> items_;
};

}  // namespace gf::testing

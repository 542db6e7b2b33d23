// A one-shot countdown (C++20's std::latch, for C++17): a task of a
// ThreadPool batch that needs the results of earlier tasks of the same batch
// waits for them. Safe because the pool hands out task indices in
// increasing order: everything waited for has been taken by a worker that
// does not wait, so it finishes.
#pragma once

#include <condition_variable>
#include <mutex>

namespace gic {

class Countdown {
 public:
  explicit Countdown(int count) : left_(count) {}

  void arrive() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (--left_ <= 0) zero_.notify_all();
  }
  // Returns once arrive() has been called `count` times; what those callers
  // wrote before arriving is visible after.
  void wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    zero_.wait(lock, [this] { return left_ <= 0; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable zero_;
  int left_;
};

}  // namespace gic

#include "grasp_in_clutter/core/planning/thread_pool.h"

#include "grasp_in_clutter/core/common/thread_priority.h"

namespace gic
{

ThreadPool::ThreadPool(int threads)
{
  if (threads <= 0) threads = std::max(1u, std::thread::hardware_concurrency());
  for (int w = 0; w < threads; ++w) workers_.emplace_back([this, w] { work(w); });
}

ThreadPool::~ThreadPool()
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::parallelFor(int count, const std::function<void(int, int)>& task)
{
  if (count <= 0) return;
  std::unique_lock<std::mutex> lock(mutex_);
  task_ = &task;
  count_ = count;
  next_ = 0;
  finished_ = 0;
  ++generation_;
  wake_.notify_all();
  done_.wait(lock, [this] { return finished_ == count_; });
  task_ = nullptr;
}

void ThreadPool::work(int worker)
{
  runAtNormalPriority();  // rollouts are the load, never real-time (thread_priority.h)
  unsigned seen = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  while (true)
  {
    wake_.wait(lock, [&] { return stop_ || (generation_ != seen && next_ < count_); });
    if (stop_) return;
    seen = generation_;
    while (next_ < count_)
    {
      const int index = next_++;
      const auto* task = task_;
      lock.unlock();
      (*task)(index, worker);
      lock.lock();
      if (++finished_ == count_) done_.notify_one();
    }
  }
}

}  // namespace gic

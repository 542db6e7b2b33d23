// One writer hands its latest value to one reader, and neither ever waits
// for the other: a triple buffer. The command thread reads its orders through
// one, so that a real-time thread never blocks on a lock that a normal thread
// holds (no priority inversion); a reader that is late sees only the newest
// value, as a driver that keeps only the latest command does.
#pragma once

#include <atomic>
#include <cstdint>

namespace gic
{

template <typename T>
class LatestValue
{
public:
  // The writer's side (one thread at a time).
  void write(const T& value)
  {
    slots_[write_] = value;
    write_ = middle_.exchange(static_cast<std::uint8_t>(write_ | kFresh), std::memory_order_acq_rel) & kIndex;
  }

  // The reader's side (one thread): true and the newest value if one was
  // written since the last read; false and `out` untouched otherwise.
  bool read(T& out)
  {
    if (!(middle_.load(std::memory_order_acquire) & kFresh)) return false;
    read_ = middle_.exchange(read_, std::memory_order_acq_rel) & kIndex;
    out = slots_[read_];
    return true;
  }

private:
  static constexpr std::uint8_t kIndex = 3, kFresh = 4;
  static_assert(std::atomic<std::uint8_t>::is_always_lock_free, "the hand-off must not lock");
  T slots_[3]{};
  std::uint8_t write_ = 0, read_ = 1;  // each side's own slot; the third is in middle_
  std::atomic<std::uint8_t> middle_{2};
};

}  // namespace gic

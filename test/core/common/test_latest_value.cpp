// The wait-free hand-off to the command thread (core/common/latest_value.h).
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "grasp_in_clutter/core/common/latest_value.h"

namespace gic
{
namespace
{

TEST(LatestValue, AReaderSeesNothingUntilAWriteThenOnlyTheNewest)
{
  LatestValue<int> v;
  int out = -1;
  EXPECT_FALSE(v.read(out));
  EXPECT_EQ(out, -1);
  v.write(1);
  v.write(2);
  v.write(3);
  ASSERT_TRUE(v.read(out));
  EXPECT_EQ(out, 3);
  EXPECT_FALSE(v.read(out));  // read once
  EXPECT_EQ(out, 3);
  v.write(4);
  ASSERT_TRUE(v.read(out));
  EXPECT_EQ(out, 4);
}

// A value is never torn, and the values a reader sees only ever grow, while
// a writer and a reader race on two threads.
TEST(LatestValue, ConcurrentReadsAreWholeAndInOrder)
{
  struct Pair
  {
    long a = 0, b = 0;  // always written equal
  };
  LatestValue<Pair> v;
  constexpr long kWrites = 200000;
  std::atomic<bool> done{false};
  long torn = 0, backwards = 0, seen = 0;
  std::thread reader(
      [&]
      {
        long last = 0;
        Pair p;
        for (bool finished = false; !finished;)
        {
          finished = done;  // one more pass after the last write
          while (v.read(p))
          {
            ++seen;
            if (p.a != p.b) ++torn;
            if (p.a < last) ++backwards;
            last = p.a;
          }
        }
        EXPECT_EQ(last, kWrites);  // the newest is never lost
      });
  for (long i = 1; i <= kWrites; ++i) v.write(Pair{i, i});
  done = true;
  reader.join();
  EXPECT_EQ(torn, 0);
  EXPECT_EQ(backwards, 0);
  EXPECT_GT(seen, 0);
}

}  // namespace
}  // namespace gic

// Real time per thread (core/common/thread_priority.h): a command thread asks
// for it itself, and the planner's threads stay normal even under chrt.
#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <functional>
#include <string>
#include <thread>

#include "grasp_in_clutter/core/common/thread_priority.h"
#include "grasp_in_clutter/core/planning/thread_pool.h"

namespace gic
{
namespace
{

int policyOfThisThread()
{
  int policy = -1;
  sched_param p{};
  pthread_getschedparam(pthread_self(), &policy, &p);
  return policy;
}

// Runs `body` in a thread that starts SCHED_FIFO, as under scripts/realtime.sh;
// false if this machine does not allow real-time priority.
bool inRealtimeThread(const std::function<void()>& body)
{
  bool allowed = false;
  std::thread t(
      [&]
      {
        sched_param p{};
        p.sched_priority = 1;
        allowed = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
        if (allowed) body();
      });
  t.join();
  return allowed;
}

// A command thread asks for real time itself; the thread that made it stays normal.
TEST(ThreadPriority, AThreadAsksForRealTimeForItselfAlone)
{
  std::string refused, inside;
  std::thread t(
      [&]
      {
        refused = runRealTime(10);
        inside = schedulingOfThisThread();
      });
  t.join();
  EXPECT_EQ(schedulingOfThisThread(), "SCHED_OTHER 0");
  if (!refused.empty())
  {
    EXPECT_NE(refused.find("ulimit -r"), std::string::npos) << refused;  // says what to fix
    GTEST_SKIP() << refused;
  }
  EXPECT_EQ(inside, "SCHED_FIFO 10");
  EXPECT_EQ(runRealTime(0), "");  // 0: left as it is
  EXPECT_EQ(schedulingOfThisThread(), "SCHED_OTHER 0");
}

TEST(ThreadPriority, ARealtimeThreadDropsToTheNormalScheduler)
{
  int before = -1, after = -1;
  const bool allowed = inRealtimeThread(
      [&]
      {
        before = policyOfThisThread();
        runAtNormalPriority();
        after = policyOfThisThread();
      });
  if (!allowed) GTEST_SKIP() << "no permission for SCHED_FIFO here (needs root or ulimit -r)";
  EXPECT_EQ(before, SCHED_FIFO);
  EXPECT_EQ(after, SCHED_OTHER);
}

// The rollout workers inherit the policy of the thread that makes the pool;
// made from a real-time thread, they still roll out at normal priority.
TEST(ThreadPriority, APoolMadeByARealtimeThreadRollsOutAtNormalPriority)
{
  std::atomic<int> realtime_tasks{0}, tasks{0};
  const bool allowed = inRealtimeThread(
      [&]
      {
        ThreadPool pool(2);
        pool.parallelFor(8,
                         [&](int, int)
                         {
                           ++tasks;
                           if (policyOfThisThread() != SCHED_OTHER) ++realtime_tasks;
                         });
      });
  if (!allowed) GTEST_SKIP() << "no permission for SCHED_FIFO here (needs root or ulimit -r)";
  EXPECT_EQ(tasks.load(), 8);
  EXPECT_EQ(realtime_tasks.load(), 0);
}

}  // namespace
}  // namespace gic

#include "grasp_in_clutter/core/common/thread_priority.h"

#include <pthread.h>
#include <sched.h>

#include <cstring>

namespace gic
{

std::string runRealTime(int priority)
{
  if (priority <= 0) return "";
  sched_param p{};
  p.sched_priority = priority;
  const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);
  if (error == 0) return "";
  return "no SCHED_FIFO priority " + std::to_string(priority) + " (" + std::strerror(error) +
         "; needs root or an rtprio limit of at least " + std::to_string(priority) +
         ": ulimit -r, /etc/security/limits.conf)";
}

void runAtNormalPriority()
{
  sched_param normal{};
  normal.sched_priority = 0;
  // Cannot fail for SCHED_OTHER on the calling thread: lowering needs no privilege.
  pthread_setschedparam(pthread_self(), SCHED_OTHER, &normal);
}

std::string schedulingOfThisThread()
{
  int policy = -1;
  sched_param p{};
  pthread_getschedparam(pthread_self(), &policy, &p);
  const char* name = policy == SCHED_FIFO ? "SCHED_FIFO" : policy == SCHED_RR ? "SCHED_RR" : "SCHED_OTHER";
  return std::string(name) + " " + std::to_string(p.sched_priority);
}

}  // namespace gic

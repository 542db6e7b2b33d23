#include "grasp_in_clutter/core/common/thread_priority.h"

#include <pthread.h>
#include <sched.h>

namespace gic
{

void runAtNormalPriority()
{
  sched_param normal{};
  normal.sched_priority = 0;
  // Cannot fail for SCHED_OTHER on the calling thread: lowering needs no privilege.
  pthread_setschedparam(pthread_self(), SCHED_OTHER, &normal);
}

}  // namespace gic

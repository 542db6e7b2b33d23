#pragma once

namespace gic
{

// The calling thread runs under the normal time-sharing scheduler
// (SCHED_OTHER), whatever policy it inherited. The launch files may run the
// nodelet manager real-time (SCHED_FIFO, arg `realtime_priority`), so that the
// command stream, the estimator, the base controller and the simulator preempt
// any other load on the machine; the threads that plan (the rollout pool, the
// goal's thread) call this, since a plan is the work that may slow down, and a
// busy real-time planner would starve everything else.
void runAtNormalPriority();

}  // namespace gic

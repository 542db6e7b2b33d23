#pragma once

#include <string>

namespace gic
{

// Real time is for the threads that send commands, and each asks for it
// itself: never a whole process (a process run under `chrt` makes every ROS
// thread real-time, and one that retries a callback another thread holds
// starves the machine). The command threads call runRealTime; the threads
// that plan call runAtNormalPriority, so that they stay normal even when a
// lab runs the process under chrt.

// The calling thread runs SCHED_FIFO at `priority` (1-99; 0: left as it is).
// Returns "" when granted, else why not (no privilege: root or an rtprio
// limit, `ulimit -r`, are needed), for the caller to warn with.
std::string runRealTime(int priority);

// The calling thread runs under the normal time-sharing scheduler
// (SCHED_OTHER), whatever policy it inherited.
void runAtNormalPriority();

// The calling thread's scheduling policy and priority, e.g. "SCHED_FIFO 10".
std::string schedulingOfThisThread();

}  // namespace gic

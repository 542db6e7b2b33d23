// How OR interleaves planning and acting (replan.overlap). Blocking, the
// paper's Alg. 2: the robot waits for every plan. Overlapped (ours): each
// re-plan is made while the action before it runs, from that action's
// predicted end, and a fresh plan while its back-off runs, so the robot
// never waits. The algorithm (online_replanning.cpp) is the same over both.
#pragma once

#include <memory>
#include <optional>

#include "grasp_in_clutter/core/planning/or_run.h"

namespace gic
{

// What one action left for lines 8-14: overlapped, the prediction of its
// end and the re-plan made from it; blocking, nothing.
struct ScheduledAction
{
  std::optional<WorldState> predicted;  // the state predicted at the action's end
  std::optional<PbstoResult> replan;    // a re-plan ready at the action's end
  bool on_course = false;               // the prediction needed no re-plan
  bool late = false;                    // a re-plan was needed but would not have been ready
};

class Schedule
{
public:
  virtual ~Schedule() = default;
  // Lines 4-7: u_0 of the plan in force runs, and the plan is shifted past it.
  virtual std::optional<Outcome> executeNextAction(OrRun& run, ScheduledAction& action) = 0;
  // Ours: the back-off the recovery policy asked for, and the fresh plan after it.
  virtual std::optional<Outcome> backOffAndPlanAfresh(OrRun& run, BackOffReason reason) = 0;
};

std::unique_ptr<Schedule> blockingSchedule();
std::unique_ptr<Schedule> overlappedSchedule();

}  // namespace gic

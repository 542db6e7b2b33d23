// The paper's schedule (Alg. 2 as written): the robot waits for every plan.
#include "grasp_in_clutter/core/planning/executors.h"
#include "grasp_in_clutter/core/planning/schedule.h"

namespace gic
{

namespace
{

class BlockingSchedule : public Schedule
{
public:
  std::optional<Outcome> executeNextAction(OrRun& run, ScheduledAction&) override
  {
    Trajectory& p = run.plan.plan;
    if (auto end = run.tracker.actions().execute(p.controls.front(), run.o.pbsto.control_duration)) return end;  // line 4
    p.controls.erase(p.controls.begin());                                                              // line 5
    if (p.states.size() > 1) p.states.erase(p.states.begin());                                         // line 6
    return std::nullopt;
  }

  std::optional<Outcome> backOffAndPlanAfresh(OrRun& run, BackOffReason reason) override
  {
    if (auto end = backOff(run.planner, run.predictor, run.tracker, reason)) return end;
    if (run.tracker.targetInPregrasp()) return std::nullopt;  // the loop grasps
    return run.planAfresh(run.tracker.actions().current());
  }
};

}  // namespace

std::unique_ptr<Schedule> blockingSchedule()
{
  return std::make_unique<BlockingSchedule>();
}

}  // namespace gic

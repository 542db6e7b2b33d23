// Naive re-planning, Alg. 3 of the paper, with our additions at named
// points: the recovery policy (recovery.h).
#include "grasp_in_clutter/core/planning/executors.h"
#include "grasp_in_clutter/core/planning/recovery.h"
#include "grasp_in_clutter/core/planning/straight_line.h"

namespace gic
{

// Alg. 3 with our levers, one run.
RunResult naiveReplanning(Pbsto& planner, ActionPredictor& predictor, ExecutionTracker& tracker, std::uint64_t seed)
{
  const PlannerOptions& o = planner.options();
  const int target = planner.cost().target();
  Recovery recovery(planner);  // ours: when to back off, and where a plan starts
  tracker.actions().observe();
  for (std::uint64_t call = 0;; ++call)  // line 1: until grasped
  {
    if (tracker.targetInPregrasp())
    {
      if (auto done = tracker.grasp()) return *done;
      // Ours: not held, the gripper is open again; back off and plan afresh.
      if (auto end = backOff(planner, predictor, tracker, BackOffReason::kNotHeld)) return tracker.finish(*end, "");
      continue;
    }
    if (recovery.clutterAhead(tracker.actions().current()))  // ours: back off past it
    {
      if (auto end = backOff(planner, predictor, tracker, recovery.take())) return tracker.finish(*end, "");
      continue;
    }
    const WorldState x = tracker.actions().current();  // line 2
    tracker.report(call == 0 ? Phase::kPlanning : Phase::kReplanning, 0.0, 0.0);
    if (auto end = tracker.checkBudget()) return tracker.finish(*end, "");
    PbstoResult plan = tracker.planning().blocking([&] {  // lines 3-4
      FreshStart start = recovery.initialStart(x);
      return planner.optimize(x, start.first, o.replan.many_iterations, seed + call, start.others);
    });
    if (recovery.unsafe(plan))  // ours: no safe candidate; the next plan starts afresh
    {
      if (auto end = backOff(planner, predictor, tracker, BackOffReason::kUnsafe)) return tracker.finish(*end, "");
      continue;
    }
    // Every rollout broke at its first step (the planning physics cannot
    // start from this state): act on one straight step rather than plan
    // again from the same state for ever.
    if (plan.plan.controls.empty())
      plan.plan.controls.push_back(
          straightStepToward(planner.model(), x, target, o.replan.initial_speed, o.pbsto.control_duration));
    for (const Control& u : plan.plan.controls)  // line 5: open loop
    {
      tracker.report(Phase::kExecuting, plan.plan.cost, 0.0);
      if (auto end = tracker.actions().execute(u, o.pbsto.control_duration)) return tracker.finish(*end, "");
    }
  }
}

}  // namespace gic

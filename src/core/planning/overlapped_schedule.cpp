// Ours (replan.overlap): the robot never waits for a plan. Each action is
// re-planned while it runs, from its predicted end; a back-off's fresh plan
// is made while the back-off runs.
#include "grasp_in_clutter/core/planning/back_off.h"
#include "grasp_in_clutter/core/planning/executors.h"
#include "grasp_in_clutter/core/planning/schedule.h"
#include "grasp_in_clutter/core/planning/state_deviation.h"

namespace gic
{

namespace
{

class OverlappedSchedule : public Schedule
{
public:
  // Observes the lead (adaptive_lead.h) before u_0's end, predicts the end
  // (ActionPredictor), shifts the plan (lines 5-6) and applies lines 8-10
  // to the prediction; if they ask for a re-plan, runs line 12 from the
  // prediction before the rest of the action. A re-plan that does not fit
  // in the lead is late: the old plan's next control runs (setFollowUp).
  std::optional<Outcome> executeNextAction(OrRun& run, ScheduledAction& step) override
  {
    ExecutionTracker& tracker = run.tracker;
    Trajectory& p = run.plan.plan;
    const Control u0 = p.controls.front();
    const double lead = tracker.planning().lead();
    if (auto end =
            tracker.actions().executeToLead(u0, run.o.pbsto.control_duration, lead, PlannerConstants::kOverlapVelocityWindow))
      return end;
    step.predicted =
        run.predictor.predict(tracker.actions().beforeLead(), tracker.actions().current(), tracker.actions().leadWindow(), u0, tracker.actions().leadRest());
    p.controls.erase(p.controls.begin());  // lines 5-6, ahead of u0's end
    if (p.states.size() > 1) p.states.erase(p.states.begin());
    // If the re-plan is late, what runs on after the boundary: the plan's next
    // control, or (none left, or a stand) the straight step the loop would take next.
    tracker.actions().setFollowUp(standsNext(p) ? run.straightStep(*step.predicted) : p.controls.front());
    step.on_course = !run.needsReplan(p, *step.predicted);  // lines 8-10 on the prediction
    if (!step.on_course && !run.planner.task().graspReady(*step.predicted))
    {
      tracker.report(Phase::kReplanning, p.cost, stateDeviation(p.states.front(), *step.predicted));
      step.replan = tracker.planning().overlapped([&] { return run.replan(*step.predicted, p); }, lead);  // line 12
      step.late = !step.replan;
    }
    return tracker.actions().executeRest();
  }

  // The back-off is scripted, so its end is predicted once it is under way,
  // and the fresh plan is made from that prediction while it runs. A plan
  // not ready at the back-off's end comes `overrun` seconds late (the same
  // rule as a late re-plan); the robot goes on backing off slowly until
  // then (PlannerConstants::kBackoffFollowSpeed) and the plan starts where it is.
  std::optional<Outcome> backOffAndPlanAfresh(OrRun& run, BackOffReason reason) override
  {
    ExecutionTracker& tracker = run.tracker;
    noteBackOff(tracker, reason);
    const double dt = run.o.pbsto.control_duration, window = PlannerConstants::kOverlapVelocityWindow;
    const double lead = dt - 2.0 * window;  // all of the back-off after its first observations
    const Control back = backOffControl(run.planner, run.predictor, tracker.actions().current());
    if (auto end = tracker.actions().executeToLead(back, dt, lead, window)) return end;
    const WorldState predicted =
        run.predictor.predict(tracker.actions().beforeLead(), tracker.actions().current(), tracker.actions().leadWindow(), back, tracker.actions().leadRest());
    const Control slow = backAlongHeading(predicted, PlannerConstants::kBackoffFollowSpeed);
    tracker.actions().setFollowUp(slow);
    if (run.planner.task().graspReady(predicted))  // the loop grasps, or plans afresh where the robot is
    {
      if (auto end = tracker.actions().executeRest()) return end;
      return tracker.targetInPregrasp() ? std::nullopt : run.planAfresh(tracker.actions().current());
    }
    tracker.report(Phase::kReplanning, run.plan.plan.cost, 0.0);
    PlanTimer::LatePlan fresh = tracker.planning().overlappedFresh(
        [&](const Pbsto::Enough& too_late) { return run.freshPlan(predicted, too_late); }, lead);
    if (auto end = tracker.actions().executeRest()) return end;
    // A prediction that did not hold is counted; the plan is taken all the
    // same, and the next action's overlapped re-plan starts from its own
    // prediction, rather than the robot stopping for a plan from the state observed.
    if (stateDeviation(predicted, tracker.actions().current()) > run.o.replan.state_deviation_threshold)
      ++tracker.result().fallback_replans;
    if (fresh.overrun > 0.0)
      if (auto end = tracker.actions().catchUp(slow, fresh.overrun)) return end;
    run.plan = std::move(fresh.plan);
    return std::nullopt;
  }
};

}  // namespace

std::unique_ptr<Schedule> overlappedSchedule()
{
  return std::make_unique<OverlappedSchedule>();
}

}  // namespace gic

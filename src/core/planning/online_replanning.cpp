// Online re-planning, Alg. 2 of the paper, with our additions at named
// points: the recovery policy (recovery.h) and, with replan.overlap, each
// action re-planned while it runs, from its predicted end.
#include <optional>

#include "grasp_in_clutter/core/planning/back_off.h"
#include "grasp_in_clutter/core/planning/executors.h"
#include "grasp_in_clutter/core/planning/recovery.h"
#include "grasp_in_clutter/core/planning/state_deviation.h"
#include "grasp_in_clutter/core/planning/straight_line.h"

namespace gic
{

namespace
{

// The plan's next action stands (or there is none). A straight line that
// has arrived (straight_line.h) stands for the rest of its length; on the
// robot a planned stand is a zero twist while the target is not yet in the
// gripper (docs/notebook/overlap.md, "Planned stands").
bool standsNext(const Trajectory& p)
{
  return p.controls.empty() || p.controls.front().isZero();
}

// Alg. 2 lines 8-10: re-plan when the plan in force (already shifted past
// the action just run) no longer ends in the goal, when x deviates from its
// prediction by more than SD_thresh, or when fewer than n_min actions are
// left (ours: or the next one stands; the loop grasps first if the target is there).
bool needsReplan(const Pbsto& planner, const Trajectory& p, const WorldState& x)
{
  const PlannerOptions& o = planner.options();
  return !planner.task().graspReady(p.states.back()) ||
         stateDeviation(p.states.front(), x) > o.replan.state_deviation_threshold ||
         static_cast<int>(p.controls.size()) < o.pbsto.min_steps || standsNext(p);
}

// Line 11: the shifted plan and one straight step from its predicted end.
std::vector<Control> warmStart(const Pbsto& planner, const Trajectory& p)
{
  const ReplanOptions& o = planner.options().replan;
  std::vector<Control> warm = p.controls;
  warm.push_back(straightStepToward(planner.model(), p.states.back(), planner.cost().target(), o.initial_speed,
                                    planner.options().pbsto.control_duration));
  return warm;
}

// Ours (replan.fresh_line): line 12's candidates beside the warm start.
std::vector<std::vector<Control>> replanAlternatives(const Pbsto& planner, const WorldState& x)
{
  if (!planner.options().replan.fresh_line) return {};
  return {initialLine(planner.model(), x, planner.cost().target(), planner.options())};
}

// Ours (replan.overlap): what happened in one action re-planned while it ran.
struct OverlappedAction
{
  std::optional<WorldState> predicted;  // the state predicted at the action's end
  std::optional<PbstoResult> replan;    // a re-plan ready at the action's end
  bool on_course = false;               // the prediction needed no re-plan
  bool late = false;                    // a re-plan was needed but would not have been ready
};

// Alg. 2 with our levers, one run. The plan in force is plan_.plan.
class OnlineReplanning
{
public:
  OnlineReplanning(Pbsto& planner, ActionPredictor& predictor, ExecutionTracker& tracker, std::uint64_t seed)
    : planner_(planner),
      predictor_(predictor),
      tracker_(tracker),
      o_(planner.options()),
      target_(planner.cost().target()),
      seed_(seed),
      recovery_(planner)
  {
  }

  RunResult run()
  {
    if (auto end = planInitially()) return tracker_.finish(*end, "");  // lines 1-2
    while (true)                                                       // line 3: until grasped
    {
      if (tracker_.targetInPregrasp())
      {
        if (auto done = tracker_.grasp()) return *done;
        recovery_.request(BackOffReason::kNotHeld);  // ours: not held, the gripper is open again
      }
      if (!recovery_.pending() && recovery_.unsafe(plan_)) recovery_.request(BackOffReason::kUnsafe);  // ours
      if (recovery_.pending())
      {
        if (auto end = backOffAndPlanAfresh()) return tracker_.finish(*end, "");
        continue;
      }
      OverlappedAction overlap;
      if (auto end = executeNextAction(overlap)) return tracker_.finish(*end, "");  // lines 4-7
      if (tracker_.targetInPregrasp()) continue;                                    // grasped at the top of the loop
      if (auto end = replanIfNeeded(overlap)) return tracker_.finish(*end, "");     // lines 8-14
    }
  }

private:
  std::uint64_t nextSeed() { return seed_ + call_++; }

  // Lines 1-2: observe, and plan with ManyIter from the straight line (ours:
  // and the approach paths).
  std::optional<Outcome> planInitially()
  {
    const WorldState& x = tracker_.observe();
    tracker_.report(Phase::kPlanning, 0.0, 0.0);
    if (auto end = tracker_.checkBudget()) return end;
    plan_ = tracker_.timePlanning(
        [&]
        {
          FreshStart start = recovery_.initialStart(x);
          return planner_.optimize(x, start.first, o_.replan.many_iterations, nextSeed(), start.others);
        });
    return std::nullopt;
  }

  // Lines 4-7: u_0 runs (ours: re-planned while it runs, replan.overlap) and
  // the plan in force is shifted past it.
  std::optional<Outcome> executeNextAction(OverlappedAction& overlap)
  {
    Trajectory& p = plan_.plan;
    if (standsNext(p))  // ours: no planned stand short of the goal; line 11's step instead
    {
      if (p.controls.empty()) p.controls.emplace_back();
      p.controls.front() = straightStepToward(planner_.model(), tracker_.current(), target_, o_.replan.initial_speed,
                                              o_.pbsto.control_duration);
    }
    tracker_.report(Phase::kExecuting, p.cost, 0.0);
    if (o_.replan.overlap) return executeOverlapped(overlap);
    if (auto end = tracker_.execute(p.controls.front(), o_.pbsto.control_duration)) return end;  // line 4
    p.controls.erase(p.controls.begin());                                                        // line 5
    if (p.states.size() > 1) p.states.erase(p.states.begin());                                   // line 6
    return std::nullopt;
  }

  // Ours (replan.overlap): observes the lead (adaptive_lead.h) before u_0's end, predicts
  // the end (ActionPredictor), shifts the plan (lines 5-6) and applies lines
  // 8-10 to the prediction; if they ask for a re-plan, runs line 12 from the
  // prediction before the rest of the action.
  std::optional<Outcome> executeOverlapped(OverlappedAction& step)
  {
    const ReplanOptions& r = o_.replan;
    Trajectory& p = plan_.plan;
    const Control u0 = p.controls.front();
    const double lead = tracker_.overlapLead();
    if (auto end = tracker_.executeToLead(u0, o_.pbsto.control_duration, lead, PlannerConstants::kOverlapVelocityWindow)) return end;
    step.predicted =
        predictor_.predict(tracker_.beforeLead(), tracker_.current(), tracker_.leadWindow(), u0, tracker_.leadRest());
    p.controls.erase(p.controls.begin());  // lines 5-6, ahead of u0's end
    if (p.states.size() > 1) p.states.erase(p.states.begin());
    // If the re-plan is late, what runs on after the boundary: the plan's next
    // control, or (none left, or a stand) the straight step the loop would take next.
    tracker_.setFollowUp(standsNext(p) ? straightStepToward(planner_.model(), *step.predicted, target_,
                                                            r.initial_speed, o_.pbsto.control_duration)
                                       : p.controls.front());
    step.on_course = !needsReplan(planner_, p, *step.predicted);  // lines 8-10 on the prediction
    if (!step.on_course && !planner_.task().graspReady(*step.predicted))
    {
      tracker_.report(Phase::kReplanning, p.cost, stateDeviation(p.states.front(), *step.predicted));
      step.replan = tracker_.timeOverlappedPlanning(
          [&]
          {
            return planner_.optimize(*step.predicted, warmStart(planner_, p), r.few_iterations, nextSeed(),
                                     replanAlternatives(planner_, *step.predicted));
          },
          lead);
      step.late = !step.replan;
    }
    return tracker_.executeRest();
  }

  // Lines 8-14 on the state just observed (line 7).
  std::optional<Outcome> replanIfNeeded(OverlappedAction& overlap)
  {
    const WorldState& now = tracker_.current();
    const bool off_course = needsReplan(planner_, plan_.plan, now);  // lines 8-10
    if (recovery_.clutterAhead(now)) return std::nullopt;  // ours: back off past it
    if (tookOverlappedReplan(overlap, now))
    {
      missed_in_a_row_ = 0;
      return std::nullopt;
    }
    if (!off_course) return std::nullopt;  // line 14: n <- n - 1 (the shift above)
    if (overlap.predicted && stateDeviation(*overlap.predicted, now) > o_.replan.state_deviation_threshold)
    {
      // The prediction did not hold. Ours: rather than stop the robot for a
      // re-plan from the state observed, the plan in force runs on, as after
      // a late re-plan, and the next action's re-plan starts from its own
      // prediction (lines 8-10 then see the deviation); only a second miss
      // in a row re-plans from the observed state, the robot waiting.
      ++tracker_.result().fallback_replans;
      if (++missed_in_a_row_ < 2) return std::nullopt;
      missed_in_a_row_ = 0;
    }
    tracker_.report(Phase::kReplanning, plan_.plan.cost, stateDeviation(plan_.plan.states.front(), now));
    if (auto end = tracker_.checkBudget()) return end;
    plan_ = tracker_.timePlanning([&] {  // lines 11-12 (ours: a fresh straight line beside the warm start)
      return planner_.optimize(now, warmStart(planner_, plan_.plan), o_.replan.few_iterations, nextSeed(),
                               replanAlternatives(planner_, now));
    });
    recovery_.afterReplan(plan_);
    return std::nullopt;
  }

  // Overlapped: when the prediction held (the observed end within SD_thresh
  // of it), take the re-plan made from it, or go on with the plan in force if
  // none was needed or it came late (its next control runs, as on the robot).
  // Otherwise false: the prediction missed (replanIfNeeded).
  bool tookOverlappedReplan(OverlappedAction& overlap, const WorldState& now)
  {
    if (!overlap.predicted || stateDeviation(*overlap.predicted, now) > o_.replan.state_deviation_threshold)
      return false;
    if (overlap.replan)
    {
      plan_ = std::move(*overlap.replan);
      recovery_.afterReplan(plan_);
      return true;
    }
    return overlap.on_course || overlap.late;
  }

  // Ours: back off (not held, no safe candidate, clutter before the target,
  // stuck), then plan from a fresh start where the gripper is: after clutter
  // not the straight line again (the push that failed), nor
  // (approach.avoid_failed_deg) a side that failed before.
  std::optional<Outcome> backOffAndPlanAfresh()
  {
    const BackOffReason reason = recovery_.take();
    if (o_.replan.overlap)
    {
      noteBackOff(tracker_, reason);
      return backOffWhilePlanningAfresh();
    }
    if (auto end = backOff(planner_, predictor_, tracker_, reason)) return end;
    if (tracker_.targetInPregrasp()) return std::nullopt;
    return planAfresh(tracker_.current());
  }

  // Ours (replan.overlap): the back-off is scripted, so its end is predicted
  // once it is under way, and the fresh plan is made from that prediction
  // while it runs: the robot does not wait. A plan not ready at the back-off's
  // end comes `overrun` seconds late (the same rule as a late re-plan); the
  // robot goes on backing off slowly until then
  // (PlannerConstants::kBackoffFollowSpeed) and the plan starts where it is.
  std::optional<Outcome> backOffWhilePlanningAfresh()
  {
    const double dt = o_.pbsto.control_duration, window = PlannerConstants::kOverlapVelocityWindow;
    const double lead = dt - 2.0 * window;  // all of the back-off after its first observations
    const Control back = backOffControl(planner_, predictor_, tracker_.current());
    if (auto end = tracker_.executeToLead(back, dt, lead, window)) return end;
    const WorldState predicted =
        predictor_.predict(tracker_.beforeLead(), tracker_.current(), tracker_.leadWindow(), back, tracker_.leadRest());
    const Control slow = backAlongHeading(predicted, PlannerConstants::kBackoffFollowSpeed);
    tracker_.setFollowUp(slow);
    if (planner_.task().graspReady(predicted))  // the loop grasps, or plans afresh where the robot is
    {
      if (auto end = tracker_.executeRest()) return end;
      return tracker_.targetInPregrasp() ? std::nullopt : planAfresh(tracker_.current());
    }
    tracker_.report(Phase::kReplanning, plan_.plan.cost, 0.0);
    double overrun = 0.0;
    PbstoResult fresh = tracker_.timeOverlappedFreshPlanning(
        [&](const Pbsto::Enough& too_late) { return freshPlan(predicted, too_late); }, lead, overrun);
    if (auto end = tracker_.executeRest()) return end;
    // A prediction that did not hold is counted; the plan is taken all the
    // same, and the next action's overlapped re-plan starts from its own
    // prediction, rather than the robot stopping for a plan from the state observed.
    if (stateDeviation(predicted, tracker_.current()) > o_.replan.state_deviation_threshold)
      ++tracker_.result().fallback_replans;
    if (overrun > 0.0)
      if (auto end = tracker_.catchUp(slow, overrun)) return end;
    plan_ = std::move(fresh);
    return std::nullopt;
  }

  // A fresh plan from x, the robot waiting for it.
  std::optional<Outcome> planAfresh(const WorldState& x)
  {
    tracker_.report(Phase::kReplanning, plan_.plan.cost, 0.0);
    if (auto end = tracker_.checkBudget()) return end;
    plan_ = tracker_.timePlanning([&] { return freshPlan(x); }, /*fresh=*/true);
    return std::nullopt;
  }

  // PBSTO from a fresh start at x (fresh_start.h).
  PbstoResult freshPlan(const WorldState& x, const Pbsto::Enough& enough = {})
  {
    FreshStart start = recovery_.freshStart(x);
    return planner_.optimize(x, start.first, o_.feasibility.backoff_iterations, nextSeed(), start.others, enough);
  }

  Pbsto& planner_;
  ActionPredictor& predictor_;
  ExecutionTracker& tracker_;
  const PlannerOptions& o_;
  const int target_;
  const std::uint64_t seed_;
  std::uint64_t call_ = 0;  // PBSTO calls so far
  PbstoResult plan_;
  Recovery recovery_;        // ours: when to back off and plan afresh, and from where
  int missed_in_a_row_ = 0;  // overlapped predictions in a row that did not hold
};

}  // namespace

RunResult onlineReplanning(Pbsto& planner, ActionPredictor& predictor, ExecutionTracker& tracker, std::uint64_t seed)
{
  return OnlineReplanning(planner, predictor, tracker, seed).run();
}

}  // namespace gic

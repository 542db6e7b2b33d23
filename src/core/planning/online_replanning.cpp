// Online re-planning, Alg. 2 of the paper, with our additions at named
// points: the recovery policy (recovery.h), and the schedule that
// interleaves planning and acting (schedule.h: blocking, the paper's, or
// overlapped). The paper's line numbers are Alg. 2's.
#include <memory>
#include <optional>

#include "grasp_in_clutter/core/planning/executors.h"
#include "grasp_in_clutter/core/planning/or_run.h"
#include "grasp_in_clutter/core/planning/schedule.h"
#include "grasp_in_clutter/core/planning/size_growth.h"
#include "grasp_in_clutter/core/planning/state_deviation.h"

namespace gic
{

namespace
{

class OnlineReplanning
{
public:
  OnlineReplanning(Pbsto& planner, ActionPredictor& predictor, ExecutionTracker& tracker, std::uint64_t seed)
    : run_(planner, predictor, tracker, seed),
      tracker_(tracker),
      schedule_(planner.options().replan.overlap ? overlappedSchedule() : blockingSchedule())
  {
    const ReplanOptions& r = planner.options().replan;
    if (r.size_growth > 0.0 && !r.overlap)
      growth_.emplace(planner.sharedModel(), planner.options().pbsto.freeze_margin, planner.base(), r.size_growth);
  }

  RunResult run()
  {
    if (auto end = planInitially()) return tracker_.finish(*end, "");  // lines 1-2
    while (true)                                                       // line 3: until grasped
    {
      if (tracker_.targetInPregrasp())
      {
        if (auto done = tracker_.grasp()) return *done;
        run_.recovery.request(BackOffReason::kNotHeld);  // ours: not held, the gripper is open again
      }
      if (!run_.recovery.pending() && run_.recovery.unsafe(run_.plan))  // ours: no safe candidate
        run_.recovery.request(BackOffReason::kUnsafe);
      if (run_.recovery.pending())  // ours: back off and plan afresh
      {
        if (auto end = schedule_->backOffAndPlanAfresh(run_, run_.recovery.take())) return tracker_.finish(*end, "");
        continue;
      }
      ScheduledAction action;
      if (auto end = executeNextAction(action)) return tracker_.finish(*end, "");  // lines 4-7
      learnSizes();                                                                // ours
      if (tracker_.targetInPregrasp()) continue;                                   // grasped at the top of the loop
      if (auto end = replanIfNeeded(action)) return tracker_.finish(*end, "");     // lines 8-14
    }
  }

private:
  // Lines 1-2: observe, and plan with ManyIter from the straight line (ours:
  // and the approach paths).
  std::optional<Outcome> planInitially()
  {
    const WorldState& x = tracker_.actions().observe();
    tracker_.report(Phase::kPlanning, 0.0, 0.0);
    if (auto end = tracker_.checkBudget()) return end;
    run_.plan = tracker_.planning().blocking(
        [&]
        {
          FreshStart start = run_.recovery.initialStart(x);
          return run_.planner.optimize(x, start.first, run_.o.replan.many_iterations, run_.nextSeed(), start.others);
        });
    return std::nullopt;
  }

  // Lines 4-7, as the schedule runs them. Ours: no planned stand short of
  // the goal; line 11's straight step instead.
  std::optional<Outcome> executeNextAction(ScheduledAction& action)
  {
    Trajectory& p = run_.plan.plan;
    if (standsNext(p))
    {
      if (p.controls.empty()) p.controls.emplace_back();
      p.controls.front() = run_.straightStep(tracker_.actions().current());
    }
    tracker_.report(Phase::kExecuting, p.cost, 0.0);
    if (growth_) started_ = {tracker_.actions().current(), p.controls.front()};
    return schedule_->executeNextAction(run_, action);
  }

  // Ours (replan.size_growth): the planning world learns from the action
  // just run, and plans on what it learnt from the next re-plan on.
  void learnSizes()
  {
    if (!growth_) return;
    const WorldState& after = tracker_.actions().current();
    const SizeGrowth::Update grown = tracker_.planning().modelUpdate(
        [&] { return growth_->observe(started_.before, started_.u, run_.o.pbsto.control_duration, after); });
    if (!grown.model) return;
    run_.planner.setModel(grown.model);
    run_.predictor.setModel(grown.model);
  }

  // Lines 8-14 on the state just observed (line 7).
  std::optional<Outcome> replanIfNeeded(ScheduledAction& action)
  {
    const WorldState& now = tracker_.actions().current();
    const bool off_course = run_.needsReplan(run_.plan.plan, now);  // lines 8-10
    if (run_.recovery.clutterAhead(now)) return std::nullopt;      // ours: back off past it
    if (tookScheduledReplan(action, now))
    {
      missed_in_a_row_ = 0;
      return std::nullopt;
    }
    if (!off_course) return std::nullopt;  // line 14: n <- n - 1 (the shift above)
    if (action.predicted && stateDeviation(*action.predicted, now) > run_.o.replan.state_deviation_threshold)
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
    tracker_.report(Phase::kReplanning, run_.plan.plan.cost, stateDeviation(run_.plan.plan.states.front(), now));
    if (auto end = tracker_.checkBudget()) return end;
    // Lines 11-12 (ours: a fresh straight line beside the warm start).
    run_.plan = tracker_.planning().blocking([&] { return run_.replan(now, run_.plan.plan); });
    run_.recovery.afterReplan(run_.plan);
    return std::nullopt;
  }

  // Overlapped: when the prediction held (the observed end within SD_thresh
  // of it), take the re-plan made from it, or go on with the plan in force if
  // none was needed or it came late (its next control runs, as on the robot).
  // Otherwise (or blocking, with no prediction) false.
  bool tookScheduledReplan(ScheduledAction& action, const WorldState& now)
  {
    if (!action.predicted || stateDeviation(*action.predicted, now) > run_.o.replan.state_deviation_threshold)
      return false;
    if (action.replan)
    {
      run_.plan = std::move(*action.replan);
      run_.recovery.afterReplan(run_.plan);
      return true;
    }
    return action.on_course || action.late;
  }

  OrRun run_;
  ExecutionTracker& tracker_;
  std::optional<SizeGrowth> growth_;  // replan.size_growth, blocking only
  struct Started
  {
    WorldState before;
    Control u = Control::Zero();
  } started_;  // the action under way: where it began, its control
  std::unique_ptr<Schedule> schedule_;
  int missed_in_a_row_ = 0;  // overlapped predictions in a row that did not hold
};

}  // namespace

RunResult onlineReplanning(Pbsto& planner, ActionPredictor& predictor, ExecutionTracker& tracker, std::uint64_t seed)
{
  return OnlineReplanning(planner, predictor, tracker, seed).run();
}

}  // namespace gic

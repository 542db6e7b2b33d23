#include "grasp_in_clutter/core/planning/or_run.h"

#include "grasp_in_clutter/core/planning/state_deviation.h"
#include "grasp_in_clutter/core/planning/straight_line.h"

namespace gic
{

bool standsNext(const Trajectory& p)
{
  return p.controls.empty() || p.controls.front().isZero();
}

OrRun::OrRun(Pbsto& planner, ActionPredictor& predictor, ExecutionTracker& tracker, std::uint64_t seed)
  : planner(planner),
    predictor(predictor),
    tracker(tracker),
    o(planner.options()),
    target(planner.cost().target()),
    recovery(planner),
    seed_(seed)
{
}

bool OrRun::needsReplan(const Trajectory& p, const WorldState& x) const
{
  return !planner.task().graspReady(p.states.back()) ||
         stateDeviation(p.states.front(), x) > o.replan.state_deviation_threshold ||
         static_cast<int>(p.controls.size()) < o.pbsto.min_steps || standsNext(p);
}

std::vector<Control> OrRun::warmStart(const Trajectory& p) const
{
  std::vector<Control> warm = p.controls;
  warm.push_back(straightStep(p.states.back()));
  return warm;
}

std::vector<std::vector<Control>> OrRun::replanAlternatives(const WorldState& x) const
{
  if (!o.replan.fresh_line) return {};
  return {initialLine(planner.model(), x, target, o)};
}

PbstoResult OrRun::replan(const WorldState& x, const Trajectory& p)
{
  return planner.optimize(x, warmStart(p), o.replan.few_iterations, nextSeed(), replanAlternatives(x));
}

Control OrRun::straightStep(const WorldState& x) const
{
  return straightStepToward(planner.model(), x, target, o.replan.initial_speed, o.pbsto.control_duration);
}

std::optional<Outcome> OrRun::planAfresh(const WorldState& x)
{
  tracker.report(Phase::kReplanning, plan.plan.cost, 0.0);
  if (auto end = tracker.checkBudget()) return end;
  plan = tracker.planning().blocking([&] { return freshPlan(x); }, /*fresh=*/true);
  return std::nullopt;
}

PbstoResult OrRun::freshPlan(const WorldState& x, const Pbsto::Enough& enough)
{
  FreshStart start = recovery.freshStart(x);
  return planner.optimize(x, start.first, o.feasibility.backoff_iterations, nextSeed(), start.others, enough);
}

}  // namespace gic

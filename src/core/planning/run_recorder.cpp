#include "grasp_in_clutter/core/planning/run_recorder.h"

namespace gic
{

void RunRecorder::planned(double wall_seconds, double charged_seconds, const PbstoResult& plan, bool fresh)
{
  result_.unstable_rollouts += plan.unstable_rollouts;
  if (planned_once_) return replanned(wall_seconds, plan, fresh);
  result_.rollout_actions += plan.rollout_actions;
  result_.initial_plan_s = wall_seconds;
  result_.initial_plan_charged_s = charged_seconds;
  planned_once_ = true;
}

void RunRecorder::plannedOverlapped(double wall_seconds, const PbstoResult& plan, bool fresh)
{
  result_.unstable_rollouts += plan.unstable_rollouts;
  replanned(wall_seconds, plan, fresh);
}

void RunRecorder::replanned(double wall_seconds, const PbstoResult& plan, bool fresh)
{
  result_.rollout_actions += plan.rollout_actions;
  result_.replan_s.push_back(wall_seconds);
  result_.replan_rollouts.push_back(plan.rollouts);
  result_.replan_rollout_actions.push_back(plan.rollout_actions);
  result_.replan_fresh.push_back(fresh);
  ++result_.replans;
}

void RunRecorder::taken(const PbstoResult& plan) const
{
  if (hooks_.on_plan) hooks_.on_plan(plan.plan);
}

void RunRecorder::report(Phase phase, double predicted_cost, double deviation) const
{
  if (!hooks_.on_progress) return;
  Progress p;
  p.phase = phase;
  p.executed_actions = result_.executed_actions;
  p.replans = result_.replans;
  p.late_replans = result_.late_replans;
  p.predicted_cost = predicted_cost;
  p.state_deviation = deviation;
  p.last_replan_s = result_.replan_s.empty() ? 0.0 : result_.replan_s.back();
  hooks_.on_progress(p);
}

}  // namespace gic

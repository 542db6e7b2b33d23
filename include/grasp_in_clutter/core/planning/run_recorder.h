// What a run records of its planning: each PBSTO call in the RunResult (the
// initial plan first, then the re-plans, fresh after a back-off or line
// 12's), and the hooks that watch the plans and the run's progress (the
// ROS nodelet's feedback and rviz).
#pragma once

#include "grasp_in_clutter/core/planning/pbsto.h"
#include "grasp_in_clutter/core/planning/run_result.h"

namespace gic
{

class RunRecorder
{
public:
  RunRecorder(RunResult& result, const RunHooks& hooks) : result_(result), hooks_(hooks) {}

  // A PBSTO call that took `wall_seconds` and cost the budget
  // `charged_seconds`: the initial plan the first time, a re-plan after
  // (`fresh`: a fresh plan after a back-off).
  void planned(double wall_seconds, double charged_seconds, const PbstoResult& plan, bool fresh);
  // A call made while the robot moved: always a re-plan.
  void plannedOverlapped(double wall_seconds, const PbstoResult& plan, bool fresh);
  // The plan the run goes on with (RunHooks::on_plan).
  void taken(const PbstoResult& plan) const;
  // The run's progress (RunHooks::on_progress).
  void report(Phase phase, double predicted_cost, double deviation) const;

private:
  void replanned(double wall_seconds, const PbstoResult& plan, bool fresh);

  RunResult& result_;
  const RunHooks& hooks_;
  bool planned_once_ = false;
};

}  // namespace gic

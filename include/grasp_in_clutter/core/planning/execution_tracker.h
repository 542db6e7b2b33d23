// One run of an executor in progress: its budget (run_budget.h), the actions
// it runs (action_runner.h), the timing of its plans (plan_timer.h), its
// grasps (grasp_attempts.h), and how it ends: the result's message and Eq.
// (2)'s terminal cost, and the zero-velocity stop on every way out.
#pragma once

#include <optional>
#include <string>

#include "grasp_in_clutter/core/planning/action_runner.h"
#include "grasp_in_clutter/core/planning/execution_world.h"
#include "grasp_in_clutter/core/planning/grasp_attempts.h"
#include "grasp_in_clutter/core/planning/pbsto.h"
#include "grasp_in_clutter/core/planning/plan_timer.h"
#include "grasp_in_clutter/core/planning/run_budget.h"
#include "grasp_in_clutter/core/planning/run_recorder.h"
#include "grasp_in_clutter/core/planning/run_result.h"

namespace gic
{

class ExecutionTracker
{
public:
  // time_limit [s]: the run's budget (replan.time_limit, or a goal's own).
  ExecutionTracker(ExecutionWorld& world, const Pbsto& planner, const RunHooks& hooks, double time_limit);
  // Commands zero velocity: whatever way a run ends, the robot stops.
  ~ExecutionTracker() { world_.stop(); }

  ActionRunner& actions() { return actions_; }
  PlanTimer& planning() { return planning_; }
  // Before planning or acting: time limit and stop request.
  std::optional<Outcome> checkBudget() const { return actions_.checkBudget(); }

  // The run's goal on the observed state (GraspTask::graspReady).
  bool targetInPregrasp() const;
  // Closes the gripper (GraspAttempts). Held, dropped or not held for the
  // last time: the run's result. Otherwise nothing: the gripper is open
  // again and the executor backs off and plans again.
  std::optional<RunResult> grasp();
  RunResult finish(Outcome outcome, std::string message);

  void report(Phase phase, double predicted_cost, double deviation) { recorder_.report(phase, predicted_cost, deviation); }
  RunResult& result() { return result_; }

private:
  std::string messageFor(Outcome outcome, std::string message) const;

  ExecutionWorld& world_;
  const Pbsto& planner_;
  RunBudget budget_;
  RunHooks hooks_;
  RunResult result_;
  RunRecorder recorder_{result_, hooks_};
  ActionRunner actions_;
  PlanTimer planning_;
  GraspAttempts grasping_;
};

}  // namespace gic

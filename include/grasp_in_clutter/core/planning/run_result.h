// What one grasping run ended with (OR or NR), and how it is reported while
// it goes on.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace gic
{

enum class Outcome
{
  kSucceeded,      // target in the pre-grasp region, nothing dropped, and held once closed
  kNotHeld,        // target in the pre-grasp region, nothing dropped, but not held once closed
  kObjectDropped,  // an object left the table: failure
  kTimedOut,       // planning wall time + executed robot time over the limit
  kStopped,        // the caller asked to stop (preempt, cancel, shutdown)
  kError,          // the execution world or the planner failed
};

const char* outcomeName(Outcome outcome);

// Why an executor backed off (ours: the recovery policy, recovery.h).
enum class BackOffReason
{
  kClutter,  // another object in line before the target (feasibility.clear_before_target)
  kStuck,    // re-plans in a row missing the goal (feasibility.stuck_replans)
  kUnsafe,   // no safe candidate (feasibility.reject_unsafe)
  kNotHeld,  // the closed gripper did not hold the target; it re-opened (replan.grasp_attempts)
};
const char* backOffReasonName(BackOffReason reason);

struct BackOff
{
  int at_action;  // actions executed before it
  BackOffReason reason;
};

struct RunResult
{
  Outcome outcome = Outcome::kError;
  std::string message;       // why, in words
  bool grasped = false;      // after closing, the target is held
  int replans = 0;           // PBSTO calls after the initial plan
  int late_replans = 0;      // overlapped re-plans not ready at the action's end (replan.overlap)
  int fallback_replans = 0;  // overlap: the observed end deviated from the prediction (the plan in force ran on)
  int executed_actions = 0;
  // Eq. (2) over the executed (observed) trajectory: the running terms of
  // every action, c_g at x_n, its last state, which is where the gripper
  // began to close when the run ends in a closing (GraspAttempts).
  double execution_cost = 0;
  double initial_plan_s = 0;  // wall time of the first PBSTO call
  // After the first move: re-planning charged to the budget + robot time
  // (ReplanOptions::charge_per_rollout_action says how planning is charged).
  double elapsed_s = 0;
  double initial_plan_charged_s = 0;  // the first PBSTO call as the budget counts it
  double planning_charged_s = 0;      // all PBSTO calls the robot waited for, as the budget counts them
  double planning_waited_s = 0;       // the same after the initial plan
  double planning_overlapped_s = 0;   // the calls made while the robot moved (replan.overlap), as charged
  // elapsed_s had every call after the initial plan that the robot waited
  // for taken the paper's mean time (RunBudget, PapersPlanningTimes).
  double elapsed_papers_s = 0;
  int rollout_actions = 0;            // actions simulated by all PBSTO calls
  std::vector<double> replan_s;       // wall time of each re-plan
  std::vector<int> replan_rollouts;   // trajectories rolled out by each re-plan
  std::vector<int> replan_rollout_actions;  // actions those trajectories simulated
  // Of each re-plan: true for a fresh plan after a back-off (from the approach
  // paths, feasibility.backoff_iterations), false for Alg. 2 line 12's.
  std::vector<bool> replan_fresh;
  std::vector<BackOff> back_offs;    // every back-off, in order (the trace's "back_offs")
  std::vector<std::string> dropped;  // objects off the table
  int unstable_rollouts = 0;         // planning rollouts discarded (physics broke)
};

enum class Phase
{
  kPlanning,
  kExecuting,
  kReplanning,
  kGrasping
};
const char* phaseName(Phase phase);

struct Progress
{
  Phase phase = Phase::kPlanning;
  int executed_actions = 0;
  int replans = 0;
  int late_replans = 0;
  double predicted_cost = 0;
  double state_deviation = 0;
  double last_replan_s = 0;
};

// Hooks an executor calls: progress for feedback, stop_requested polled
// before every action and every PBSTO call.
struct WorldState;
struct Trajectory;
struct RunHooks
{
  std::function<void(const Progress&)> on_progress;
  std::function<bool()> stop_requested;
  // After every PBSTO call: the new plan and the states it predicts (rviz, traces).
  std::function<void(const Trajectory&)> on_plan;
  // After every executed action: the control and the state observed after it.
  std::function<void(const Eigen::Vector4d& control, const WorldState& observed)> on_step;
};

}  // namespace gic

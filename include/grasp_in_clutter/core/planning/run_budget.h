// A run's time budget (replan.time_limit, or a goal's own): planning as
// charged plus the robot time executed. A PBSTO call is charged
// replan.charge_per_rollout_action per rollout action (the study, so that
// outcomes do not depend on how busy the machine is), or at 0 its wall time
// (the robot), or with replan.charge_papers_times the paper's mean time for
// its kind of call.
//
// Beside the charge that counts, every call the robot waited for is also
// charged the paper's way, so that one run gives the elapsed time in both
// accountings (RunResult::elapsed_paper_s).
#pragma once

#include "grasp_in_clutter/core/planning/pbsto.h"
#include "grasp_in_clutter/core/planning/planner_options.h"

namespace gic
{

// The paper's measured means (Sec. V, "Simulation Results"): a PBSTO plan of
// 50 iterations took 28 s, a one-iteration update of OR 0.4 s.
struct PapersPlanningTimes
{
  static constexpr double kPlan = 28.0;
  static constexpr double kUpdate = 0.4;
};

class RunBudget
{
public:
  RunBudget(double time_limit, const ReplanOptions& options)
    : time_limit_(time_limit),
      charge_per_rollout_action_(options.charge_per_rollout_action),
      papers_times_(options.charge_papers_times),
      few_iterations_(options.few_iterations)
  {
  }

  // What a PBSTO call that took `wall_seconds` costs the budget [s].
  double charge(double wall_seconds, const PbstoResult& plan) const
  {
    if (papers_times_) return papersCharge(plan);
    return charge_per_rollout_action_ > 0.0 ? plan.rollout_actions * charge_per_rollout_action_ : wall_seconds;
  }
  // The paper's time for a call: an update when it was asked for no more
  // than FewIter iterations, else a plan.
  double papersCharge(const PbstoResult& plan) const
  {
    return plan.iteration_limit <= few_iterations_ ? PapersPlanningTimes::kUpdate : PapersPlanningTimes::kPlan;
  }
  // A call the robot waited for, charged `seconds`.
  void addPlanning(double seconds, const PbstoResult& plan)
  {
    planning_s_ += seconds;
    if (waited_calls_++ > 0) papers_replanning_s_ += papersCharge(plan);  // the first is the initial plan
  }
  // Ours: a change of the planning world the robot waited for
  // (size_growth.h), of `rollout_actions` simulated actions taking
  // `wall_seconds`: charged as a PBSTO call of that many rollout actions.
  // The paper has none, so its accounting charges nothing.
  void addModelUpdate(double wall_seconds, int rollout_actions)
  {
    if (papers_times_) return;
    planning_s_ += charge_per_rollout_action_ > 0.0 ? rollout_actions * charge_per_rollout_action_ : wall_seconds;
  }
  // A call made while the robot moved, charged `seconds`: not counted.
  void addOverlapped(double seconds) { overlapped_s_ += seconds; }
  void addRobotTime(double seconds) { robot_s_ += seconds; }

  double planning() const { return planning_s_; }  // waited for, the initial plan's included
  double overlapped() const { return overlapped_s_; }
  double elapsed() const { return planning_s_ + robot_s_; }
  // The same run's elapsed time after its first move (the paper's elapsed
  // time), had every call it waited for taken the paper's time.
  double papersElapsedAfterInitialPlan() const { return papers_replanning_s_ + robot_s_; }
  bool runOut() const { return elapsed() > time_limit_; }
  double limit() const { return time_limit_; }

private:
  double time_limit_, charge_per_rollout_action_;
  bool papers_times_;
  int few_iterations_;
  int waited_calls_ = 0;
  double planning_s_ = 0.0, papers_replanning_s_ = 0.0, overlapped_s_ = 0.0, robot_s_ = 0.0;
};

}  // namespace gic

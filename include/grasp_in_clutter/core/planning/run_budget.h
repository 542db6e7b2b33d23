// A run's time budget (replan.time_limit, or a goal's own): planning as
// charged plus the robot time executed. A PBSTO call is charged
// replan.charge_per_rollout_action per rollout action (the study, so that
// outcomes do not depend on how busy the machine is) or, at 0, its wall
// time (the robot).
#pragma once

#include "grasp_in_clutter/core/planning/pbsto.h"

namespace gic
{

class RunBudget
{
public:
  RunBudget(double time_limit, double charge_per_rollout_action)
    : time_limit_(time_limit), charge_per_rollout_action_(charge_per_rollout_action)
  {
  }

  // What a PBSTO call that took `wall_seconds` costs the budget [s].
  double charge(double wall_seconds, const PbstoResult& plan) const
  {
    return charge_per_rollout_action_ > 0.0 ? plan.rollout_actions * charge_per_rollout_action_ : wall_seconds;
  }
  void addPlanning(double seconds) { planning_s_ += seconds; }
  void addRobotTime(double seconds) { robot_s_ += seconds; }

  double planning() const { return planning_s_; }  // all planning charged, the initial plan's included
  double elapsed() const { return planning_s_ + robot_s_; }
  bool runOut() const { return elapsed() > time_limit_; }
  double limit() const { return time_limit_; }

private:
  double time_limit_, charge_per_rollout_action_;
  double planning_s_ = 0.0, robot_s_ = 0.0;
};

}  // namespace gic

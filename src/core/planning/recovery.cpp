#include "grasp_in_clutter/core/planning/recovery.h"

namespace gic
{

Recovery::Recovery(const Pbsto& planner) : planner_(planner), failed_(planner.options().approach.avoid_failed) {}

void Recovery::request(BackOffReason reason)
{
  pending_ = true;
  reason_ = reason;
}

BackOffReason Recovery::take()
{
  pending_ = false;
  return reason_;
}

bool Recovery::unsafe(const PbstoResult& plan) const
{
  return planner_.options().feasibility.reject_unsafe && !plan.safe;
}

bool Recovery::clutterAhead(const WorldState& now)
{
  if (!backOffFromClutter(planner_.model(), planner_.options(), now, planner_.cost().target(), failed_)) return false;
  failed_.remember(now.robot[kRobotRotation]);  // the side that met it
  stuck_ = 0;
  request(BackOffReason::kClutter);
  skip_straight_ = true;
  return true;
}

void Recovery::afterReplan(const PbstoResult& plan)
{
  stuck_ = planner_.task().graspReady(plan.plan.states.back()) ? 0 : stuck_ + 1;
  const int patience = planner_.options().feasibility.stuck_replans;
  if (patience <= 0 || stuck_ < patience) return;
  stuck_ = 0;
  request(BackOffReason::kStuck);
}

FreshStart Recovery::initialStart(const WorldState& x)
{
  return gic::freshStart(planner_.model(), x, planner_.cost().target(), planner_.options(), false, failed_);
}

FreshStart Recovery::freshStart(const WorldState& x)
{
  FreshStart start =
      gic::freshStart(planner_.model(), x, planner_.cost().target(), planner_.options(), skip_straight_, failed_);
  skip_straight_ = false;
  return start;
}

}  // namespace gic

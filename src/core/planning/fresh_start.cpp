#include "grasp_in_clutter/core/planning/fresh_start.h"

#include <cmath>

#include "grasp_in_clutter/core/planning/approach_paths.h"
#include "grasp_in_clutter/core/planning/straight_line.h"

namespace gic
{

namespace
{

// The straight line's arrival heading: from the gripper at the target.
double bearingToTarget(const WorldState& x, int target)
{
  const Eigen::Vector2d to_target = x.objects[target].position.head<2>() - x.robot.head<2>();
  return std::atan2(to_target.y(), to_target.x());
}

// The arrival angles from `bearing` that a plan afresh offers: the straight
// line's (0) and each path's, less the straight line when `skip_straight`
// and less those `failed` blocks; all blocked: `exhausted`, and all of them.
std::vector<double> offeredAngles(const PlannerOptions& o, double bearing, bool skip_straight,
                                  const FailedApproaches& failed, bool& exhausted)
{
  std::vector<double> angles;
  if (!skip_straight || o.approach.angles.empty()) angles.push_back(0.0);
  angles.insert(angles.end(), o.approach.angles.begin(), o.approach.angles.end());
  std::vector<double> open;
  for (double angle : angles)
    if (!failed.blocks(bearing + angle)) open.push_back(angle);
  exhausted = open.empty();
  return exhausted ? angles : open;
}

}  // namespace

void FailedApproaches::remember(double heading)
{
  if (enabled() && !exhausted_) headings_.push_back(heading);
}

bool FailedApproaches::blocks(double heading) const
{
  for (double failed : headings_)
    if (std::abs(std::remainder(heading - failed, 2.0 * M_PI)) < window_) return true;
  return false;
}

void FailedApproaches::exhaust()
{
  headings_.clear();
  exhausted_ = true;
}

bool backOffFromClutter(const WorldModel& model, const PlannerOptions& o, const WorldState& now, int target,
                        const FailedApproaches& failed)
{
  return o.feasibility.clear_before_target && !failed.exhausted() &&
         model.clutterBeforeObject(now, target, PlannerConstants::kClearReach);
}

std::vector<Control> initialLine(const WorldModel& model, const WorldState& x, int target, const PlannerOptions& o)
{
  return straightLineControls(model, x, target, o.replan.initial_actions, o.replan.initial_speed,
                              o.pbsto.control_duration);
}

FreshStart freshStart(const WorldModel& model, const WorldState& x, int target, const PlannerOptions& o,
                      bool skip_straight, FailedApproaches& failed)
{
  const double bearing = bearingToTarget(x, target);
  bool exhausted = false;
  std::vector<double> open = offeredAngles(o, bearing, skip_straight, failed, exhausted);
  if (exhausted) failed.exhaust();
  FreshStart start;
  for (double angle : open)
  {
    std::vector<Control> controls =
        angle == 0.0 ? initialLine(model, x, target, o)
                     : approachControls(model, x, target, {angle, PlannerConstants::kViaDistance}, o.replan.initial_actions,
                                        o.replan.initial_speed, o.pbsto.control_duration);
    if (start.first.empty())
      start.first = std::move(controls);
    else
      start.others.push_back(std::move(controls));
  }
  return start;
}

}  // namespace gic

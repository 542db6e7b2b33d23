#include "grasp_in_clutter/core/planning/fresh_start.h"

#include <algorithm>
#include <cmath>

#include "grasp_in_clutter/core/planning/approach_paths.h"
#include "grasp_in_clutter/core/planning/straight_line.h"

namespace gic {

namespace {

// `x` with the gripper at the goal pose of an approach arriving at `heading`
// (the target at the grasp point) and nothing else moved.
WorldState arrivedFrom(const WorldModel& model, const WorldState& x, int target, double heading) {
  WorldState arrived = x;
  const Eigen::Vector2d palm = palmAtGrasp(model, x.objects[target].position.head<2>(), heading);
  arrived.robot[kRobotX] = palm.x();
  arrived.robot[kRobotY] = palm.y();
  arrived.robot[kRobotRotation] = heading;
  return arrived;
}

// The straight line's arrival heading: from the gripper at the target.
double bearingToTarget(const WorldState& x, int target) {
  const Eigen::Vector2d to_target = x.objects[target].position.head<2>() - x.robot.head<2>();
  return std::atan2(to_target.y(), to_target.x());
}

// The arrival angles from `bearing` that a plan afresh offers: the straight
// line's (0) and each path's, less the straight line when `skip_straight`
// and less those `failed` blocks; all blocked: `exhausted`, and all of them.
std::vector<double> offeredAngles(const PlannerOptions& o, double bearing, bool skip_straight,
                                  const FailedApproaches& failed, bool& exhausted) {
  std::vector<double> angles;
  if (!skip_straight || o.approach.angles.empty()) angles.push_back(0.0);
  angles.insert(angles.end(), o.approach.angles.begin(), o.approach.angles.end());
  std::vector<double> open;
  for (double angle : angles)
    if (!failed.blocks(bearing + angle)) open.push_back(angle);
  exhausted = open.empty();
  return exhausted ? angles : open;
}

constexpr double kClearStep = 0.01;  // [m] between the poses tested along an approach

}  // namespace

bool sideIsClear(const WorldModel& model, const WorldState& x, int target, double heading,
                 const PlannerOptions& o) {
  const double reach = o.feasibility.clear_reach, margin = o.feasibility.clear_target_margin;
  const WorldState arrived = arrivedFrom(model, x, target, heading);
  if (!o.approach.clear_along_approach) return !model.clutterBeforeObject(arrived, target, reach, margin);
  // Farther back than the tips' reach past the grasp point, the target is
  // out of reach and the test cannot fire.
  const Eigen::Vector2d along(std::cos(heading), std::sin(heading));
  const double stretch = model.gripper().fingertips + reach;
  WorldState at = arrived;
  for (double back = 0.0; back <= stretch + 1e-9; back += kClearStep) {
    at.robot[kRobotX] = arrived.robot[kRobotX] - back * along.x();
    at.robot[kRobotY] = arrived.robot[kRobotY] - back * along.y();
    if (model.clutterBeforeObject(at, target, reach, margin)) return false;
  }
  return true;
}

void FailedApproaches::remember(double heading) {
  if (enabled() && !exhausted_) headings_.push_back(heading);
}

bool FailedApproaches::blocks(double heading) const {
  for (double failed : headings_)
    if (std::abs(std::remainder(heading - failed, 2.0 * M_PI)) < window_) return true;
  return false;
}

namespace {

// `now` is where an earlier back-off started (feasibility.clear_repeat_*):
// the gripper within the distance and the turn of it, the target within
// half the distance of where it was then.
bool repeatsABackOff(const FeasibilityOptions& f, const WorldState& now, int target,
                     const std::vector<WorldState>& earlier) {
  for (const WorldState& e : earlier) {
    const double moved = (now.robot.head<2>() - e.robot.head<2>()).norm();
    const double turned = std::abs(std::remainder(now.robot[kRobotRotation] - e.robot[kRobotRotation], 2.0 * M_PI));
    const double pushed = (now.objects[target].position.head<2>() - e.objects[target].position.head<2>()).norm();
    if (moved < f.clear_repeat_distance && turned < f.clear_repeat_turn && pushed < 0.5 * f.clear_repeat_distance)
      return true;
  }
  return false;
}

}  // namespace

bool backOffFromClutter(const WorldModel& model, const PlannerOptions& o, const WorldState& now, int target,
                        const std::vector<WorldState>& earlier, const FailedApproaches& failed) {
  const FeasibilityOptions& f = o.feasibility;
  const int backoffs = static_cast<int>(earlier.size());
  if (!f.clear_before_target || (f.clear_attempts > 0 && backoffs >= f.clear_attempts) || failed.exhausted())
    return false;
  if (f.clear_once_per_side && failed.blocks(now.robot[kRobotRotation])) return false;
  if (f.clear_repeat_distance > 0.0 && repeatsABackOff(f, now, target, earlier)) return false;
  if (!model.clutterBeforeObject(now, target, f.clear_reach, f.clear_target_margin)) return false;
  if (!f.clear_needs_open_side) return true;
  // The sides the plan afresh would offer once this heading is remembered,
  // the straight line being the approach that just met the clutter.
  FailedApproaches after = failed;
  after.remember(now.robot[kRobotRotation]);
  const double bearing = bearingToTarget(now, target);
  bool exhausted = false;
  for (double angle : offeredAngles(o, bearing, /*skip_straight=*/true, after, exhausted))
    if (sideIsClear(model, now, target, bearing + angle, o)) return true;
  return false;
}

void FailedApproaches::exhaust() {
  headings_.clear();
  exhausted_ = true;
}

std::vector<Control> initialLine(const WorldModel& model, const WorldState& x, int target,
                                 const PlannerOptions& o) {
  const ReplanOptions& r = o.replan;
  const double dt = o.pbsto.control_duration;
  const int n = r.line_to_goal ? std::max(r.initial_actions, actionsToReach(model, x, target, r.initial_speed, dt))
                               : r.initial_actions;
  return straightLineControls(model, x, target, n, r.initial_speed, dt);
}

FreshStart freshStart(const WorldModel& model, const WorldState& x, int target, const PlannerOptions& o,
                      bool skip_straight, FailedApproaches& failed) {
  const double bearing = bearingToTarget(x, target);
  bool exhausted = false;
  std::vector<double> open = offeredAngles(o, bearing, skip_straight, failed, exhausted);
  if (exhausted) failed.exhaust();
  if (o.approach.prefer_clear && !failed.headings().empty()) {
    std::vector<double> clear;
    for (double angle : open)
      if (sideIsClear(model, x, target, bearing + angle, o)) clear.push_back(angle);
    if (!clear.empty()) open = std::move(clear);
  }
  FreshStart start;
  for (double angle : open) {
    std::vector<Control> controls =
        angle == 0.0 ? initialLine(model, x, target, o)
                     : approachControls(model, x, target, {angle, o.approach.via_distance},
                                        o.replan.initial_actions, o.replan.initial_speed,
                                        o.pbsto.control_duration);
    if (start.first.empty())
      start.first = std::move(controls);
    else
      start.others.push_back(std::move(controls));
  }
  return start;
}

}  // namespace gic

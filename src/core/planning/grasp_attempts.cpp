#include "grasp_in_clutter/core/planning/grasp_attempts.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gic
{

GraspAttempts::GraspAttempts(ExecutionWorld& world, ActionRunner& actions, const WorldModel& model,
                             const CostModel& cost, const ReplanOptions& options, RunResult& result)
  : world_(world), actions_(actions), model_(model), cost_(cost), options_(options), result_(result)
{
}

std::optional<RunEnd> GraspAttempts::attempt()
{
  // Eq. (2)'s x_n is the end of the executed controls; the closing moves the
  // target within the fingers by an amount no plan decides
  // (docs/planner.md, "Cost, Eq. (2)").
  closing_terminal_ = cost_.terminal(actions_.current());
  const double opening_before = actions_.current().robot[kGripperOpening];
  result_.grasped = world_.closeGripper(cost_.target(), Control(0.0, 0.0, 0.0, PlannerConstants::kCloseRate),
                                        PlannerConstants::kCloseDuration);
  ++attempts_;
  // An object can leave the table while the gripper closes: that is a drop.
  const WorldState& after = actions_.observe();
  const double opening_after = after.robot[kGripperOpening];
  result_.dropped = model_.objectsOffTable(after);
  if (!result_.dropped.empty())
  {
    result_.grasped = false;
    return RunEnd{Outcome::kObjectDropped, ""};
  }
  if (result_.grasped) return RunEnd{Outcome::kSucceeded, "the target is in the gripper"};
  if (attempts_ >= options_.grasp_attempts)
  {
    // The openings tell a gripper that closed on nothing or let go from one
    // that never moved (a command that did not reach it).
    std::ostringstream m;
    m.setf(std::ios::fixed);
    m.precision(3);
    m << "the target was in the pre-grasp region but the closed gripper does not hold it (" << attempts_
      << (attempts_ == 1 ? " attempt" : " attempts") << "; the last closing took the opening from " << opening_before
      << " m to " << opening_after << " m)";
    return RunEnd{Outcome::kNotHeld, m.str()};
  }
  closing_terminal_.reset();  // the run goes on from the re-opened gripper
  return openAgain();
}

// Opens at the closing rate, long enough to reach the full opening. With
// replan.overlap the robot never stands: it backs off slowly meanwhile
// (PlannerConstants::kBackoffFollowSpeed), as before the fresh plan that follows.
std::optional<RunEnd> GraspAttempts::openAgain()
{
  const WorldState& now = actions_.current();
  const double open_time = (model_.scene().robot.gripper - now.robot[kGripperOpening]) / -PlannerConstants::kCloseRate;
  const double back = options_.overlap ? PlannerConstants::kBackoffFollowSpeed : 0.0;
  const double heading = now.robot[kRobotRotation];
  const Control reopen(-back * std::cos(heading), -back * std::sin(heading), 0.0, -PlannerConstants::kCloseRate);
  if (auto end = actions_.execute(reopen, std::max(open_time, PlannerConstants::kCloseDuration)))
    return RunEnd{*end, ""};
  return std::nullopt;
}

}  // namespace gic

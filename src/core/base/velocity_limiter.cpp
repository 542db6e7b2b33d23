#include "grasp_in_clutter/core/base/velocity_limiter.h"

#include <algorithm>
#include <cmath>

namespace gic
{

namespace
{

// The largest s in [0, 1] with s * |v| <= limit for each (|v|, limit) pair.
double scaleWithin(double linear, double max_linear, double angular, double max_angular)
{
  double s = 1.0;
  if (linear > max_linear) s = std::min(s, max_linear / linear);
  if (angular > max_angular) s = std::min(s, max_angular / angular);
  return s;
}

}  // namespace

BaseTwist limitTwist(const BaseTwist& command, const BaseTwist& previous, double dt, const VelocityLimits& limits)
{
  // The command scaled as a whole, so that the twist keeps its direction
  // and the gripper its path: a speed or a turn rate over its limit slows
  // all three components alike.
  const double s = scaleWithin(std::hypot(command.vx, command.vy), limits.max_linear, std::abs(command.wz),
                               limits.max_angular);
  BaseTwist out{s * command.vx, s * command.vy, s * command.wz};
  if (dt > 0.0)
  {
    // And the change from the previous output, as a whole: the output moves
    // straight toward the limited command.
    const double dvx = out.vx - previous.vx, dvy = out.vy - previous.vy, dw = out.wz - previous.wz;
    const double a = scaleWithin(std::hypot(dvx, dvy), limits.max_linear_accel * dt, std::abs(dw),
                                 limits.max_angular_accel * dt);
    out = {previous.vx + a * dvx, previous.vy + a * dvy, previous.wz + a * dw};
  }
  return out;
}

Eigen::Vector3d limitGripperVelocity(const Eigen::Vector3d& wanted, double base_theta, const GripperInBase& mount,
                                     const VelocityLimits& limits, BaseTwist& twist, double dt)
{
  twist = limitTwist(gripperToBaseTwist(wanted, base_theta, mount), twist, dt, limits);
  return baseTwistToGripper(twist, base_theta, mount);
}

}  // namespace gic

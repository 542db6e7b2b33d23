// Velocity and acceleration limits for the base (after ros_controllers'
// diff_drive_controller speed_limiter): limit the command, then its change
// over dt. Each limit scales the whole twist (vx, vy, w) alike, so that its
// direction is kept and the gripper, which the twist moves through the fixed
// mount, stays on its path; linear limits act on the norm of (vx, vy).
#pragma once

#include "grasp_in_clutter/core/base/base_transform.h"

namespace gic
{

struct VelocityLimits
{
  double max_linear = 1.1;         // m/s (the Ridgeback's)
  double max_linear_accel = 2.5;   // m/s^2
  double max_angular = 2.0;        // rad/s
  double max_angular_accel = 1.0;  // rad/s^2
};

// The limited command, given the previous output and the time since it.
BaseTwist limitTwist(const BaseTwist& command, const BaseTwist& previous, double dt, const VelocityLimits& limits);

// What the base makes of a wanted gripper velocity (table frame) while it
// heads base_theta: the twist it needs through the mount, limited from
// `twist` over dt (dt 0: the speed caps only), and the gripper velocity that
// limited twist gives. `twist` becomes the limited twist.
Eigen::Vector3d limitGripperVelocity(const Eigen::Vector3d& wanted, double base_theta, const GripperInBase& mount,
                                     const VelocityLimits& limits, BaseTwist& twist, double dt);

}  // namespace gic

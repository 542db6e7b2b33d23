// What config/robot.yaml says of the base, for code without ROS (the study's
// execution world): the gripper's mount and the base's limits, the task's
// caps applied as the base controller applies them.
#pragma once

#include <string>

#include "grasp_in_clutter/core/base/base_transform.h"
#include "grasp_in_clutter/core/base/velocity_limiter.h"

namespace gic
{

struct BaseConfig
{
  GripperInBase mount{0.8, 0.0, 0.0};
  VelocityLimits limits{0.5, 2.5, 1.0, 1.0};  // the Ridgeback's, under the task's caps
};

// Reads gripper_in_base, limits and task_limits of a robot.yaml (other keys
// are the nodelets'); throws InputError naming the file and the field.
BaseConfig loadBaseConfig(const std::string& path);

}  // namespace gic

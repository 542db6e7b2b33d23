// Where plans are executed and states observed (paper, "Experiments and
// Results": the execution world). OR and NR see only this interface: the
// in-process MuJoCo world (SimExecutionWorld) for studies and tests, and the
// ROS topics of the real or simulated robot (the planner nodelet).
#pragma once

#include <string>

#include "grasp_in_clutter/core/physics/world_state.h"

namespace gic {

class ExecutionWorld {
 public:
  virtual ~ExecutionWorld() = default;

  // x_current, in the planning world's object order.
  virtual WorldState observe() = 0;
  // Applies u for `duration` seconds of robot time. False with a reason if
  // the robot could not (a fault, the physics broke, a stop was requested).
  virtual bool execute(const Control& u, double duration, std::string& problem) = 0;
  // Applies `closing` (a negative opening rate, and the robot's motion while
  // the fingers close) for `duration`; true when the gripper then holds the object.
  virtual bool closeGripper(int object, const Control& closing, double duration) = 0;
  // Commands zero velocity (every exit path of an executor calls it).
  virtual void stop() = 0;
};

}  // namespace gic

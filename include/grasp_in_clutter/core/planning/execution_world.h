// Where plans are executed and states observed (paper, "Experiments and
// Results": the execution world). OR and NR see only this interface: the
// in-process MuJoCo world (SimExecutionWorld) for studies and tests, and the
// ROS topics of the real or simulated robot (the planner nodelet).
#pragma once

#include <string>

#include "grasp_in_clutter/core/physics/world_state.h"

namespace gic
{

class ExecutionWorld
{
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

  // Overlapped re-planning (replan.overlap) runs one action in parts, the
  // caller observing and re-planning between them. startAction applies u
  // for its first `run_for` seconds and returns while u goes on;
  // continueAction returns when `until` seconds from the action's start are
  // over. Here, for worlds whose time stands still while the caller plans
  // (the in-process one), the parts are execute() calls; the ROS world keeps
  // streaming u in between and waits only for what is left.
  virtual bool startAction(const Control& u, double duration, double run_for, std::string& problem)
  {
    (void)duration;
    pending_control_ = u;
    pending_done_ = run_for;
    return execute(u, run_for, problem);
  }
  // What to command from the action's end on if the caller is still busy
  // then (a late re-plan): the plan in force's next control, or a straight
  // step toward the target when none is left. Only a
  // world whose time runs while the caller plans needs it.
  virtual void setFollowUp(const Control& next) { (void)next; }
  virtual bool continueAction(double until, std::string& problem)
  {
    const double part = until - pending_done_;
    pending_done_ = until;
    return part <= 0.0 || execute(pending_control_, part, problem);
  }
  // True when the robot goes on moving while the caller plans (the ROS
  // world); false when time stands still meanwhile (the in-process world).
  virtual bool timeRunsWhilePlanning() const { return false; }
  // Seconds of the current action applied so far, as the world ran them.
  // The in-process world runs whole physics steps, so its parts end on the
  // step nearest the time asked for; velocities differenced from two
  // observations within an action divide by the difference of these.
  virtual double actionTime() const { return pending_done_; }

protected:
  Control pending_control_ = Control::Zero();
  double pending_done_ = 0.0;  // seconds of the action applied so far
};

}  // namespace gic

// Whether the UR5 still holds the gripper where the planner assumes it: the
// joints at the configured hold pose, within a tolerance, and the robot
// program running and not paused. A protective stop, an arm nudged away or a driver gone
// quiet all make the fixed gripper-in-base transform wrong, so the planner
// must not go on. ROS-free; the arm_monitor nodelet feeds it /joint_states
// and the UR driver's robot_program_running, safety_mode and robot_mode.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace gic
{

struct ArmHoldOptions
{
  std::vector<std::string> joints;  // the UR5's joint names, as /joint_states has them
  std::vector<double> positions;    // the hold pose [rad], one per joint
  double tolerance = 0.02;          // rad a joint may be from its hold position
  double timeout = 0.5;             // s without joint states: a fault
};

class ArmHold
{
public:
  // Throws std::invalid_argument naming what is wrong with the options.
  explicit ArmHold(ArmHoldOptions options);

  // A joint_states message (names and positions) arriving at `now` [s].
  void onJointStates(const std::vector<std::string>& names, const std::vector<double>& positions, double now);
  // The driver's robot_program_running (latched, sent on change), arriving at `now`.
  void onProgramRunning(bool running, double now);
  // The driver's safety_mode and robot_mode (ur_dashboard_msgs/SafetyMode and
  // RobotMode, latched): anything but NORMAL or REDUCED, and anything but
  // RUNNING, is a fault that names the mode. Never heard is no fault (a
  // driver that does not publish them still has robot_program_running).
  void onSafetyMode(int mode);
  void onRobotMode(int mode);
  // The driver's speed_scaling_factor (std_msgs/Float64, 125 Hz): the speed
  // slider times the robot's own scaling, which pausing the program brings
  // to 0 while robot_program_running stays true (ur_robot_driver's
  // controllers.md). 0 is a fault; never heard is none.
  void onSpeedScaling(double factor);

  // Why the arm does not hold the gripper, naming the joint or the program;
  // nothing when it does. With count_silence false, messages not heard yet
  // are no fault, only what was heard is judged (while the drivers start);
  // joint states heard and then silent for the timeout still are.
  std::optional<std::string> fault(double now, bool count_silence = true) const;

private:
  ArmHoldOptions options_;
  std::vector<std::optional<double>> seen_;  // the last position of each hold joint, if any message had it
  std::optional<double> joints_at_, program_at_;
  bool program_running_ = false;
  std::optional<int> safety_mode_, robot_mode_;
  std::optional<double> speed_scaling_;
};

}  // namespace gic

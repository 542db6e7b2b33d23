// robotiq_emulator: the Robotiq 2F driver's two topics in front of the
// simulated gripper (launch/emulated_drivers.launch), so that the stack's
// robotiq_adapter is tested against the driver's interface. Like the driver
// it takes Robotiq2FGripperRobotOutput and reports Robotiq2FGripperRobotInput
// at the driver's slow status rate (status_rate, about 2 Hz over Modbus RTU).
// Like the gripper it moves only once activated (rACT 1 after a reset, for
// activation_time) and goes to rPR when rGTO is set. When its fingers stop
// (under 1 cm/s over stall_time) short of rPR, they have met an object: it
// reports gOBJ 2 (1 when opening) and, force-limited, presses no harder.
// Fault injection: a byte on
// emulator/robotiq_fault sets gFLT (0 clears it); while faulty it ignores
// commands. lose_first_outputs > 0 drops that many commands first, as a
// driver whose subscription is not connected yet when they are written.
// The simulated gripper is driven on emulator/gripper/command and read on
// emulator/gripper/opening (metres).
#include <nodelet/nodelet.h>
#include <robotiq_2f_gripper_control/Robotiq2FGripper_robot_input.h>
#include <robotiq_2f_gripper_control/Robotiq2FGripper_robot_output.h>
#include <ros/ros.h>
#include <std_msgs/Float64.h>
#include <std_msgs/UInt8.h>
#include <pluginlib/class_list_macros.hpp>

#include <cmath>
#include <cstdlib>
#include <mutex>

#include "grasp_in_clutter/core/base/robotiq_registers.h"
#include "grasp_in_clutter/ros/params.h"
#include "grasp_in_clutter/ros/start_up.h"

namespace gic::ros_bridge
{

using RobotiqInput = robotiq_2f_gripper_control::Robotiq2FGripper_robot_input;
using RobotiqOutput = robotiq_2f_gripper_control::Robotiq2FGripper_robot_output;

class RobotiqEmulatorNodelet : public nodelet::Nodelet
{
private:
  void onInit() override
  {
    startOrExplain(getName(), [this] { start(); });
  }

  void start()
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    options_ = robotiqParams(pnh);
    activation_time_ = positiveParam(pnh, "activation_time", 1.0);
    stall_time_ = positiveParam(pnh, "stall_time", 0.3);
    to_lose_ = pnh.param("lose_first_outputs", 0);
    status_pub_ = nh.advertise<RobotiqInput>("Robotiq2FGripperRobotInput", 1);
    gripper_pub_ = nh.advertise<std_msgs::Float64>("emulator/gripper/command", 1);
    output_sub_ = nh.subscribe("Robotiq2FGripperRobotOutput", 1, &RobotiqEmulatorNodelet::onOutput, this);
    opening_sub_ = nh.subscribe("emulator/gripper/opening", 1, &RobotiqEmulatorNodelet::onOpening, this);
    fault_sub_ = nh.subscribe<std_msgs::UInt8>("emulator/robotiq_fault", 1,
                                               [this](const std_msgs::UInt8::ConstPtr& m)
                                               {
                                                 std::lock_guard<std::mutex> lock(mutex_);
                                                 fault_ = m->data;
                                               });
    status_timer_ = nh.createTimer(ros::Duration(1.0 / positiveParam(pnh, "status_rate", 2.0)),
                                   &RobotiqEmulatorNodelet::report, this);
  }

  void onOutput(const RobotiqOutput& out)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (to_lose_ > 0)
    {
      --to_lose_;
      return;
    }
    const ros::Time now = ros::Time::now();
    if (!out.rACT)
      active_since_ = ros::Time();  // a reset
    else if (!command_.rACT)
      active_since_ = now;  // 0 -> 1: the activation starts
    const bool moved = out.rPR != command_.rPR || out.rGTO != command_.rGTO;
    command_ = out;
    if (moved && active(now) && out.rGTO && fault_ == 0)
    {
      drive(openingFromByte(out.rPR, options_));
      object_ = 0;
      moving_ = true;
      window_start_ = now;
      window_opening_ = opening_;
    }
  }

  void drive(double opening)
  {
    std_msgs::Float64 target;
    target.data = opening;
    gripper_pub_.publish(target);
  }

  void onOpening(const std_msgs::Float64& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    opening_ = msg.data;
    const ros::Time now = ros::Time::now();
    if (!moving_ || (now - window_start_).toSec() < stall_time_) return;
    const double speed = std::abs(opening_ - window_opening_) / (now - window_start_).toSec();
    window_start_ = now;
    window_opening_ = opening_;
    if (speed > 0.01) return;
    moving_ = false;
    const uint8_t position = positionByte(opening_, options_);
    if (std::abs(int(position) - int(command_.rPR)) <= 2) return;  // arrived
    const bool closing = command_.rPR > position;
    object_ = closing ? 2 : 1;
    drive(opening_ + (closing ? -0.002 : 0.002));  // at the force limit: press no harder
  }

  bool active(const ros::Time& now) const
  {
    return command_.rACT && !active_since_.isZero() && (now - active_since_).toSec() >= activation_time_;
  }

  void report(const ros::TimerEvent&)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    RobotiqInput s;
    s.gACT = command_.rACT;
    s.gGTO = command_.rGTO;
    s.gSTA = active(now) ? 3 : (command_.rACT ? 1 : 0);
    s.gFLT = fault_;
    s.gPR = command_.rPR;
    s.gPO = positionByte(opening_, options_);
    if (s.gSTA == 3 && s.gGTO) s.gOBJ = std::abs(int(s.gPO) - int(s.gPR)) <= 2 ? 3 : object_;
    status_pub_.publish(s);
  }

  std::mutex mutex_;
  RobotiqOptions options_;
  double activation_time_ = 1.0, stall_time_ = 0.3, opening_ = 0.0, window_opening_ = 0.0;
  RobotiqOutput command_;
  bool moving_ = false;                    // towards rPR, not yet arrived or stalled
  ros::Time active_since_, window_start_;  // the stall check's window
  int to_lose_ = 0;                        // lose_first_outputs still to drop
  uint8_t fault_ = 0, object_ = 0;          // gOBJ 1 or 2 once the fingers met an object
  ros::Publisher status_pub_, gripper_pub_;
  ros::Subscriber output_sub_, opening_sub_, fault_sub_;
  ros::Timer status_timer_;
};

}  // namespace gic::ros_bridge

PLUGINLIB_EXPORT_CLASS(gic::ros_bridge::RobotiqEmulatorNodelet, nodelet::Nodelet)

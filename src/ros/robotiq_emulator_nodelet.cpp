// robotiq_emulator: the Robotiq 2F driver's two topics in front of the
// simulated gripper (launch/emulated_drivers.launch), so that the stack's
// robotiq_adapter is tested against the driver as it behaves. Where each
// behaviour comes from:
//
// - The driver (robotiq_2f_gripper_control, nodes/Robotiq2FGripperRtuNode.py
//   and src/.../baseRobotiq2FGripper.py): a callback on
//   Robotiq2FGripperRobotOutput only replaces the message to send
//   (refreshCommand, each field clamped to its range); one loop reads the
//   status, publishes it on Robotiq2FGripperRobotInput and then writes the
//   latest command (sendCommand), again every loop, unthrottled. So the
//   status comes once a loop and a command written between two loops that
//   another replaced is never sent. Before any command it writes nothing.
// - The loop's period: about 0.456 s (2.19 Hz) over Modbus RTU, of which the
//   command's write_registers takes about 0.4 s (ros-industrial robotiq issue
//   201, measured with rostopic hz): robotiq/loop_period and
//   robotiq/write_time in config/emulated_drivers.yaml.
// - The gripper (the 2F-85/2F-140 manual's registers): rACT 0 resets it
//   (gACT 0, gSTA 0, a major fault cleared); a rising edge of rACT starts the
//   activation (gSTA 1, then 3 after activation_time); only an active gripper
//   without a fault moves, to rPR when rGTO is set. When its fingers stop
//   (under 1 cm/s over stall_time) short of rPR they have met an object: gOBJ
//   2 (1 when opening), and, force-limited, it presses no harder.
//
// Start-up states (robotiq/startup): reset (a gripper just powered on),
// active, fault (gACT 1 with gFLT robotiq/startup_fault, e.g. 0x0D after an
// obstructed activation or 0x0F after an automatic release: only a reset and
// a new activation clear it), never_activates (the activation never ends).
// Fault injection: a byte on emulator/robotiq_fault sets gFLT (0 clears it).
// lose_first_outputs > 0 drops that many commands first, as a driver whose
// subscription is not connected yet when they are published.
// The simulated gripper is driven on emulator/gripper/command and read on
// emulator/gripper/opening (metres).
#include <nodelet/nodelet.h>
#include <robotiq_2f_gripper_control/Robotiq2FGripper_robot_input.h>
#include <robotiq_2f_gripper_control/Robotiq2FGripper_robot_output.h>
#include <ros/ros.h>
#include <std_msgs/Float64.h>
#include <std_msgs/UInt8.h>
#include <pluginlib/class_list_macros.hpp>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>
#include <stdexcept>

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
    activation_time_ = positiveParam(pnh, "robotiq/activation_time", 1.0);
    stall_time_ = positiveParam(pnh, "robotiq/stall_time", 0.3);
    write_time_ = positiveParam(pnh, "robotiq/write_time", 0.4);
    const double loop_period = positiveParam(pnh, "robotiq/loop_period", 0.456);
    if (write_time_ >= loop_period)
      throw std::invalid_argument(pnh.resolveName("robotiq/write_time") + " must be shorter than robotiq/loop_period");
    to_lose_ = pnh.param("lose_first_outputs", 0);
    startUp(param<std::string>(pnh, "robotiq/startup", "reset"), param(pnh, "robotiq/startup_fault", 0x0D), pnh);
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
    loop_timer_ = nh.createTimer(ros::Duration(loop_period), &RobotiqEmulatorNodelet::loop, this);
  }

  void startUp(const std::string& state, int fault, const ros::NodeHandle& pnh)
  {
    if (state == "active" || state == "fault")
    {
      registers_.rACT = 1;
      active_since_ = ros::Time(1e-9);  // long ago: active
      if (state == "fault") fault_ = static_cast<uint8_t>(fault);
    }
    else if (state == "never_activates")
      never_activates_ = true;
    else if (state != "reset")
      throw std::invalid_argument(pnh.resolveName("robotiq/startup") + ": '" + state +
                                  "' is not reset, active, fault or never_activates");
  }

  // refreshCommand: the latest message replaces the one to send, clamped.
  void onOutput(const RobotiqOutput& out)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (to_lose_ > 0)
    {
      --to_lose_;
      return;
    }
    RobotiqOutput clamped = out;
    clamped.rACT = std::min<uint8_t>(clamped.rACT, 1);
    clamped.rGTO = std::min<uint8_t>(clamped.rGTO, 1);
    clamped.rATR = std::min<uint8_t>(clamped.rATR, 1);
    latest_ = clamped;
  }

  // mainLoop: the status read and published, then the latest command written
  // (it reaches the gripper once write_registers returns).
  void loop(const ros::TimerEvent&)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    status_pub_.publish(status(ros::Time::now()));
    if (!latest_) return;
    const RobotiqOutput sent = *latest_;
    write_timer_ = getNodeHandle().createTimer(
        ros::Duration(write_time_),
        [this, sent](const ros::TimerEvent&)
        {
          std::lock_guard<std::mutex> lock(mutex_);
          apply(sent);
        },
        true);
  }

  // The gripper takes a write of its output registers.
  void apply(const RobotiqOutput& out)
  {
    const ros::Time now = ros::Time::now();
    if (!out.rACT)
    {
      active_since_ = ros::Time();  // a reset clears a major fault
      if (robotiqFaultNeedsReset(fault_)) fault_ = 0;
    }
    else if (!registers_.rACT)
      active_since_ = now;  // the rising edge: the activation starts
    const bool moved = out.rPR != registers_.rPR || out.rGTO != registers_.rGTO;
    registers_ = out;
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
    if (std::abs(int(position) - int(registers_.rPR)) <= 2) return;  // arrived
    const bool closing = registers_.rPR > position;
    object_ = closing ? 2 : 1;
    drive(opening_ + (closing ? -0.002 : 0.002));  // at the force limit: press no harder
  }

  bool active(const ros::Time& now) const
  {
    return registers_.rACT && !never_activates_ && !active_since_.isZero() &&
           (now - active_since_).toSec() >= activation_time_;
  }

  RobotiqInput status(const ros::Time& now) const
  {
    RobotiqInput s;
    s.gACT = registers_.rACT;
    s.gGTO = registers_.rGTO;
    s.gSTA = active(now) ? 3 : (registers_.rACT && !active_since_.isZero() ? 1 : 0);
    s.gFLT = fault_;
    s.gPR = registers_.rPR;
    s.gPO = positionByte(opening_, options_);
    if (s.gSTA == 3 && s.gGTO) s.gOBJ = std::abs(int(s.gPO) - int(s.gPR)) <= 2 ? 3 : object_;
    return s;
  }

  std::mutex mutex_;
  RobotiqOptions options_;
  double activation_time_ = 1.0, stall_time_ = 0.3, write_time_ = 0.4, opening_ = 0.0, window_opening_ = 0.0;
  std::optional<RobotiqOutput> latest_;  // refreshCommand's message; none before the first
  RobotiqOutput registers_;              // what the gripper was last written
  bool moving_ = false, never_activates_ = false;  // moving: towards rPR, not yet arrived or stalled
  ros::Time active_since_, window_start_;          // the rising edge of rACT; the stall check's window
  int to_lose_ = 0;                                // lose_first_outputs still to drop
  uint8_t fault_ = 0, object_ = 0;                 // gOBJ 1 or 2 once the fingers met an object
  ros::Publisher status_pub_, gripper_pub_;
  ros::Subscriber output_sub_, opening_sub_, fault_sub_;
  ros::Timer loop_timer_, write_timer_;
};

}  // namespace gic::ros_bridge

PLUGINLIB_EXPORT_CLASS(gic::ros_bridge::RobotiqEmulatorNodelet, nodelet::Nodelet)

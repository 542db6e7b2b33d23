// robotiq_adapter: the stack's gripper topics over the Robotiq 2F driver
// (robotiq_2f_gripper_control, which takes Robotiq2FGripperRobotOutput and
// reports Robotiq2FGripperRobotInput). The base controller's opening command
// (gripper/command, metres) becomes a position byte (core/base/
// robotiq_registers.h: a closing closes fully, so that the gripper stops on
// the object with the configured force, as the model's closing does) with
// the configured speed, written only when the byte changes and at most every
// min_write_period; the driver's gPO
// comes back as gripper/opening, gOBJ as gripper/object_detected (latched).
// At start-up it resets and activates a gripper that is not active (with a
// warning: the fingers open and close fully), each write held as the latest
// until the status shows it (core/base/robotiq_activation.h); one that does
// not activate within robotiq/activation_timeout, or faults while it
// activates, presses the e-stop naming why. Nothing is written before the
// driver has subscribed, and a command the driver's status does not echo
// (gPR) within resend_after is written again. A fault (gFLT) of an active
// gripper presses the e-stop with the fault in words, so the base stops and
// the goal ends with it.
#include <nodelet/nodelet.h>
#include <robotiq_2f_gripper_control/Robotiq2FGripper_robot_input.h>
#include <robotiq_2f_gripper_control/Robotiq2FGripper_robot_output.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float64.h>
#include <pluginlib/class_list_macros.hpp>

#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>

#include "grasp_in_clutter/core/base/robotiq_activation.h"
#include "grasp_in_clutter/core/base/robotiq_registers.h"
#include "grasp_in_clutter/ros/e_stop_button.h"
#include "grasp_in_clutter/ros/params.h"
#include "grasp_in_clutter/ros/start_up.h"

namespace gic::ros_bridge
{

using RobotiqInput = robotiq_2f_gripper_control::Robotiq2FGripper_robot_input;
using RobotiqOutput = robotiq_2f_gripper_control::Robotiq2FGripper_robot_output;

class RobotiqAdapterNodelet : public nodelet::Nodelet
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
    gate_.emplace(options_.min_write_period, options_.resend_after);
    activation_.emplace(options_.activation_timeout);
    estop_ = std::make_unique<EStopButton>(nh, "robotiq adapter");
    output_pub_ = nh.advertise<RobotiqOutput>("Robotiq2FGripperRobotOutput", 1);
    opening_pub_ = nh.advertise<std_msgs::Float64>("gripper/opening", 1);
    object_pub_ = nh.advertise<std_msgs::Bool>("gripper/object_detected", 1, true);
    input_sub_ = nh.subscribe("Robotiq2FGripperRobotInput", 1, &RobotiqAdapterNodelet::onStatus, this);
    command_sub_ = nh.subscribe("gripper/command", 1, &RobotiqAdapterNodelet::onCommand, this);
    timer_ = nh.createTimer(ros::Duration(options_.min_write_period), &RobotiqAdapterNodelet::write, this);
  }

  void onCommand(const std_msgs::Float64& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!position_) return;  // where the fingers are decides what a request means
    if (const auto byte = commandByte(msg.data, *position_, options_)) target_ = byte;
  }

  void onStatus(const RobotiqInput& status)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    position_ = status.gPO;
    std_msgs::Float64 opening;
    opening.data = openingFromByte(status.gPO, options_);
    opening_pub_.publish(opening);
    const bool object = status.gOBJ == 1 || status.gOBJ == 2;
    if (object != object_detected_)
    {
      object_detected_ = object;
      std_msgs::Bool m;
      m.data = object;
      object_pub_.publish(m);
    }
    const double now = ros::Time::now().toSec();
    gate_->echoed(status.gPR, now);
    const bool was_active = activation_->active();
    activation_->onStatus({status.gACT, status.gSTA, status.gFLT}, now);
    if (!was_active && activation_->active())
    {
      NODELET_INFO("robotiq_adapter: the gripper is active");
      gate_->forget();  // the next command is written whatever the last one was
    }
    if (!activation_->failure().empty() && !failure_pressed_)
    {
      failure_pressed_ = true;
      const std::string reason = estop_->press(activation_->failure());
      if (!reason.empty()) NODELET_ERROR("%s: e-stop pressed", reason.c_str());
    }
    if (activation_->active() && status.gFLT != 0)
    {
      char code[8];
      std::snprintf(code, sizeof code, "0x%02X", status.gFLT);
      const std::string reason =
          estop_->press(std::string("Robotiq gripper fault ") + code + " (gFLT): " + robotiqFaultText(status.gFLT));
      if (!reason.empty()) NODELET_ERROR("%s: e-stop pressed", reason.c_str());
    }
  }

  // Every period: the activation's write while it runs (the driver sends the
  // latest it has, once a loop), then the commands.
  void write(const ros::TimerEvent&)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (output_pub_.getNumSubscribers() == 0) return;  // the driver would not hear it
    RobotiqOutput out;
    out.rSP = static_cast<uint8_t>(options_.speed);
    out.rFR = static_cast<uint8_t>(options_.force);
    switch (activation_->write())
    {
      case RobotiqActivation::Write::kReset:
        if (!warned_)
          NODELET_WARN("robotiq_adapter: activating the gripper: its fingers open and close fully, keep them clear");
        warned_ = true;
        output_pub_.publish(out);  // rACT 0
        return;
      case RobotiqActivation::Write::kActivate:
        out.rACT = 1;  // rGTO 0: no move of its own after the activation's
        output_pub_.publish(out);
        return;
      case RobotiqActivation::Write::kNothing:
        if (!activation_->active()) return;  // no status yet, or failed
        break;
    }
    if (!target_ || !gate_->shouldWrite(*target_, ros::Time::now().toSec())) return;
    out.rACT = 1;
    out.rGTO = 1;
    out.rPR = *target_;
    output_pub_.publish(out);
  }

  std::mutex mutex_;
  RobotiqOptions options_;
  std::optional<RobotiqCommandGate> gate_;
  std::optional<uint8_t> target_, position_;  // the byte to write; gPO
  std::optional<RobotiqActivation> activation_;
  bool warned_ = false, failure_pressed_ = false, object_detected_ = false;
  std::unique_ptr<EStopButton> estop_;
  ros::Publisher output_pub_, opening_pub_, object_pub_;
  ros::Subscriber input_sub_, command_sub_;  // after what they write, so destroyed before it
  ros::Timer timer_;
};

}  // namespace gic::ros_bridge

PLUGINLIB_EXPORT_CLASS(gic::ros_bridge::RobotiqAdapterNodelet, nodelet::Nodelet)

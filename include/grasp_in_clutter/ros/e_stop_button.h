// A monitor's hand on the stack's e-stop (the arm monitor's, the Robotiq
// adapter's): press() publishes e_stop true and the reason on e_stop_reason,
// both latched, unless the e-stop is pressed already. Called while a fault
// lasts, it presses again whenever the e-stop is released; it never releases
// it: the operator does (rostopic pub -1 /e_stop std_msgs/Bool false).
#pragma once

#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/String.h>

#include <atomic>
#include <string>

namespace gic::ros_bridge
{

class EStopButton
{
public:
  // who: the monitor, the reason's first words ("arm monitor").
  EStopButton(ros::NodeHandle& nh, std::string who) : who_(std::move(who))
  {
    estop_pub_ = nh.advertise<std_msgs::Bool>("e_stop", 1, true);
    reason_pub_ = nh.advertise<std_msgs::String>("e_stop_reason", 1, true);
    estop_sub_ = nh.subscribe<std_msgs::Bool>("e_stop", 1,
                                              [this](const std_msgs::Bool::ConstPtr& m) { pressed_ = m->data; });
  }

  // The reason it pressed with, or "" if the e-stop was pressed already.
  std::string press(const std::string& fault)
  {
    if (pressed_.exchange(true)) return "";  // our own message comes back to the subscriber too
    std_msgs::String reason;
    reason.data = who_ + ": " + fault;
    reason_pub_.publish(reason);  // first, so the planner has it when the press arrives
    std_msgs::Bool press;
    press.data = true;
    estop_pub_.publish(press);
    return reason.data;
  }

private:
  std::string who_;
  std::atomic<bool> pressed_{false};
  ros::Publisher estop_pub_, reason_pub_;
  ros::Subscriber estop_sub_;  // last, so destroyed before what it writes
};

}  // namespace gic::ros_bridge

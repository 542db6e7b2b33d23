// ur_robot_driver's safety_mode and robot_mode topics (ur_dashboard_msgs/
// SafetyMode and RobotMode: one byte, `mode`), read and written without the
// ur_dashboard_msgs package, which Debian does not have: as
// topic_tools::ShapeShifter messages of the driver's own type name and md5
// (computed by genmsg from ur_dashboard_msgs/msg/*.msg of
// Universal_Robots_ROS_Driver).
#pragma once

#include <ros/ros.h>
#include <topic_tools/shape_shifter.h>

#include <optional>
#include <string>

namespace gic::ros_bridge
{

struct UrModeType
{
  const char* datatype;
  const char* md5;
  const char* definition;
  bool is_signed;  // int8 mode (RobotMode), else uint8
};

extern const UrModeType kSafetyModeType;  // ur_dashboard_msgs/SafetyMode
extern const UrModeType kRobotModeType;   // ur_dashboard_msgs/RobotMode

// The message's mode, or nothing (and `problem` says why) when it is not of `type`.
std::optional<int> readUrMode(const topic_tools::ShapeShifter& msg, const UrModeType& type, std::string& problem);

// A latched publisher of `type` on `topic`, and a message of it.
ros::Publisher advertiseUrMode(ros::NodeHandle& nh, const std::string& topic, const UrModeType& type);
void publishUrMode(const ros::Publisher& pub, const UrModeType& type, int mode);

}  // namespace gic::ros_bridge

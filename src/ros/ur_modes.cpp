#include "grasp_in_clutter/ros/ur_modes.h"

#include <cstdint>
#include <vector>

namespace gic::ros_bridge
{

const UrModeType kSafetyModeType{"ur_dashboard_msgs/SafetyMode", "5da08725a63d4237bad689481131a84b",
                                 "uint8 NORMAL=1\nuint8 REDUCED=2\nuint8 PROTECTIVE_STOP=3\nuint8 RECOVERY=4\n"
                                 "uint8 SAFEGUARD_STOP=5\nuint8 SYSTEM_EMERGENCY_STOP=6\n"
                                 "uint8 ROBOT_EMERGENCY_STOP=7\nuint8 VIOLATION=8\nuint8 FAULT=9\n"
                                 "uint8 VALIDATE_JOINT_ID=10\nuint8 UNDEFINED_SAFETY_MODE=11\n"
                                 "uint8 AUTOMATIC_MODE_SAFEGUARD_STOP=12\n"
                                 "uint8 SYSTEM_THREE_POSITION_ENABLING_STOP=13\n\nuint8 mode\n",
                                 false};
const UrModeType kRobotModeType{"ur_dashboard_msgs/RobotMode", "73b72d58742c4889c47118411b03a3b4",
                                "int8 NO_CONTROLLER=-1\nint8 DISCONNECTED=0\nint8 CONFIRM_SAFETY=1\n"
                                "int8 BOOTING=2\nint8 POWER_OFF=3\nint8 POWER_ON=4\nint8 IDLE=5\n"
                                "int8 BACKDRIVE=6\nint8 RUNNING=7\nint8 UPDATING_FIRMWARE=8\n\nint8 mode\n",
                                true};

std::optional<int> readUrMode(const topic_tools::ShapeShifter& msg, const UrModeType& type, std::string& problem)
{
  if (msg.getDataType() != type.datatype || msg.size() != 1)
  {
    problem = "a " + msg.getDataType() + " of " + std::to_string(msg.size()) + " bytes, not a " + type.datatype;
    return std::nullopt;
  }
  std::uint8_t byte = 0;
  ros::serialization::OStream out(&byte, 1);
  msg.write(out);
  return type.is_signed ? static_cast<int>(static_cast<std::int8_t>(byte)) : static_cast<int>(byte);
}

ros::Publisher advertiseUrMode(ros::NodeHandle& nh, const std::string& topic, const UrModeType& type)
{
  topic_tools::ShapeShifter prototype;
  prototype.morph(type.md5, type.datatype, type.definition, "");
  return prototype.advertise(nh, topic, 1, true);
}

void publishUrMode(const ros::Publisher& pub, const UrModeType& type, int mode)
{
  topic_tools::ShapeShifter msg;
  msg.morph(type.md5, type.datatype, type.definition, "");
  std::uint8_t byte = static_cast<std::uint8_t>(mode);
  ros::serialization::IStream in(&byte, 1);
  msg.read(in);
  pub.publish(msg);
}

}  // namespace gic::ros_bridge

// Reading ROS parameters with the same rule as the core's YAML: a value of the
// wrong type or out of range is an error that names the parameter.
#pragma once

#include <ros/node_handle.h>

#include <stdexcept>
#include <string>

#include "grasp_in_clutter/core/base/base_transform.h"
#include "grasp_in_clutter/core/base/mocap_frames.h"
#include "grasp_in_clutter/core/base/robot_config.h"
#include "grasp_in_clutter/core/base/robotiq_registers.h"
#include "grasp_in_clutter/ros/conversions.h"

namespace gic::ros_bridge
{

template <typename T>
T param(const ros::NodeHandle& nh, const std::string& name, const T& fallback)
{
  T value = fallback;
  if (nh.hasParam(name) && !nh.getParam(name, value))
    throw std::invalid_argument("parameter " + nh.resolveName(name) + " has the wrong type");
  return value;
}

inline double positiveParam(const ros::NodeHandle& nh, const std::string& name, double fallback)
{
  const double value = param(nh, name, fallback);
  if (!(value > 0.0)) throw std::invalid_argument("parameter " + nh.resolveName(name) + " must be positive");
  return value;
}

// gripper_in_base: {x, y, yaw} (config/robot.yaml).
inline GripperInBase mountParam(const ros::NodeHandle& nh)
{
  GripperInBase m;
  m.x = param(nh, "gripper_in_base/x", 0.8);
  m.y = param(nh, "gripper_in_base/y", 0.0);
  m.yaw = param(nh, "gripper_in_base/yaw", 0.0);
  return m;
}

// gripper_in_base, limits and task_limits (config/robot.yaml): the mount and
// the Ridgeback's limits under the task's caps, as loadBaseConfig reads the
// file. The base controller applies them; the planner's rollouts predict them.
BaseConfig baseParams(const ros::NodeHandle& nh);

// A planar pose {x, y, yaw} under `name`; zero where absent.
inline PlanarPose2 planarParam(const ros::NodeHandle& nh, const std::string& name)
{
  return {param(nh, name + "/x", 0.0), param(nh, name + "/y", 0.0), param(nh, name + "/yaw", 0.0)};
}

// A pose {x, y, z, yaw} under `name` (the table in the mocap frame).
inline RigidPose rigidParam(const ros::NodeHandle& nh, const std::string& name)
{
  RigidPose p;
  p.position = Eigen::Vector3d(param(nh, name + "/x", 0.0), param(nh, name + "/y", 0.0), param(nh, name + "/z", 0.0));
  p.orientation = Eigen::AngleAxisd(param(nh, name + "/yaw", 0.0), Eigen::Vector3d::UnitZ());
  return p;
}

// pivot (top or centre) and pivots ({body: [x, y, z]}) of config/mocap.yaml.
PivotOffsets pivotParams(const ros::NodeHandle& nh);

// robotiq: {max_opening, open_byte, closed_byte, speed, force,
// min_write_period, resend_after, close_threshold} of config/robot.yaml, validated.
RobotiqOptions robotiqParams(const ros::NodeHandle& nh);

// The stack's tf frames: `~frame_prefix` (default "gic/") before "table",
// "gripper" and each object's name. The mocap drivers broadcast frames under
// the rigid bodies' own names (mocap_optitrack's child_frame_id,
// vrpn_client_ros's tracker name), so ours must not be those names.
struct StackFrames
{
  std::string prefix = "gic/";
  std::string table() const { return prefix + "table"; }
  std::string of(const std::string& name) const { return prefix + name; }
};

// ~frame_prefix, validated: not empty (the frames would be the rigid bodies'
// names), no leading '/' (tf2 rejects it).
StackFrames framesParam(const ros::NodeHandle& nh);
// The scene parameters: ~scene_file, ~seed, ~objects, ~difficult, ~uncertainty.
SceneRequest sceneParams(const ros::NodeHandle& nh);

// A rigid body's pose topic: `format` with {body} replaced
// (mocap_node/{body}/pose for mocap_optitrack, vrpn_client_node/{body}/pose
// for vrpn_client_ros).
std::string bodyTopic(const std::string& format, const std::string& body);

}  // namespace gic::ros_bridge

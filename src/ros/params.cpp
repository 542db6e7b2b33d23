#include "grasp_in_clutter/ros/params.h"

#include <algorithm>

#include <xmlrpcpp/XmlRpcValue.h>

namespace gic::ros_bridge
{

namespace
{

double number(XmlRpc::XmlRpcValue& v)
{
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) return static_cast<double>(v);
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) return static_cast<int>(v);
  throw std::invalid_argument("not a number");
}

}  // namespace

BaseConfig baseParams(const ros::NodeHandle& nh)
{
  BaseConfig c;
  c.mount = mountParam(nh);
  VelocityLimits& l = c.limits;
  l.max_linear = positiveParam(nh, "limits/max_linear", 1.1);
  l.max_linear_accel = positiveParam(nh, "limits/max_linear_accel", 2.5);
  l.max_angular = positiveParam(nh, "limits/max_angular", 2.0);
  l.max_angular_accel = positiveParam(nh, "limits/max_angular_accel", 1.0);
  // The task's caps below the hardware's.
  l.max_linear = std::min(l.max_linear, positiveParam(nh, "task_limits/max_linear", l.max_linear));
  l.max_angular = std::min(l.max_angular, positiveParam(nh, "task_limits/max_angular", l.max_angular));
  return c;
}

PivotOffsets pivotParams(const ros::NodeHandle& nh)
{
  PivotOffsets pivots;
  const std::string rule = param<std::string>(nh, "pivot", "centre");
  if (rule != "centre" && rule != "top")
    throw std::invalid_argument("parameter " + nh.resolveName("pivot") + " is '" + rule + "': give top or centre");
  pivots.on_top = rule == "top";
  XmlRpc::XmlRpcValue map;
  if (!nh.getParam("pivots", map)) return pivots;
  const std::string where = "parameter " + nh.resolveName("pivots");
  if (map.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    throw std::invalid_argument(where + " must map rigid bodies to [x, y, z]");
  for (auto& [body, value] : map)
  {
    if (value.getType() != XmlRpc::XmlRpcValue::TypeArray || value.size() != 3)
      throw std::invalid_argument(where + "/" + body + " must be [x, y, z] in metres");
    try
    {
      pivots.per_body[body] = Eigen::Vector3d(number(value[0]), number(value[1]), number(value[2]));
    }
    catch (const std::invalid_argument&)
    {
      throw std::invalid_argument(where + "/" + body + " must be [x, y, z] in metres");
    }
  }
  return pivots;
}

RobotiqOptions robotiqParams(const ros::NodeHandle& nh)
{
  RobotiqOptions o;
  o.max_opening = positiveParam(nh, "robotiq/max_opening", o.max_opening);
  o.open_byte = param(nh, "robotiq/open_byte", o.open_byte);
  o.closed_byte = param(nh, "robotiq/closed_byte", o.closed_byte);
  o.speed = param(nh, "robotiq/speed", o.speed);
  o.force = param(nh, "robotiq/force", o.force);
  o.min_write_period = positiveParam(nh, "robotiq/min_write_period", o.min_write_period);
  o.resend_after = positiveParam(nh, "robotiq/resend_after", o.resend_after);
  o.activation_timeout = positiveParam(nh, "robotiq/activation_timeout", o.activation_timeout);
  o.close_threshold = positiveParam(nh, "robotiq/close_threshold", o.close_threshold);
  try
  {
    validate(o);
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(nh.resolveName("robotiq") + ": " + e.what());
  }
  return o;
}

StackFrames framesParam(const ros::NodeHandle& nh)
{
  StackFrames f;
  f.prefix = param(nh, "frame_prefix", f.prefix);
  if (f.prefix.empty())
    throw std::invalid_argument("parameter " + nh.resolveName("frame_prefix") +
                                " is empty: the stack's frames would take the rigid bodies' names, which the mocap "
                                "drivers broadcast on tf");
  if (f.prefix[0] == '/')
    throw std::invalid_argument("parameter " + nh.resolveName("frame_prefix") + " '" + f.prefix +
                                "' starts with '/', which tf2 rejects");
  return f;
}

SceneRequest sceneParams(const ros::NodeHandle& nh)
{
  SceneRequest r;
  r.scene_file = param<std::string>(nh, "scene_file", r.scene_file);
  r.seed = param(nh, "seed", r.seed);
  r.other_objects = param(nh, "objects", r.other_objects);
  r.difficult = param(nh, "difficult", r.difficult);
  r.uncertainty = param<std::string>(nh, "uncertainty", r.uncertainty);
  return r;
}

std::string bodyTopic(const std::string& format, const std::string& body)
{
  const std::string key = "{body}";
  const size_t at = format.find(key);
  if (at == std::string::npos) throw std::invalid_argument("pose topic '" + format + "' has no {body}");
  return format.substr(0, at) + body + format.substr(at + key.size());
}

}  // namespace gic::ros_bridge

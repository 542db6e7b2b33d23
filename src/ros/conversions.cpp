#include "grasp_in_clutter/ros/conversions.h"

#include <cmath>

#include "grasp_in_clutter/core/scene/random_scene.h"
#include "grasp_in_clutter/core/scene/scene_file.h"
#include "grasp_in_clutter/core/scene/uncertainty.h"

namespace gic::ros_bridge
{

geometry_msgs::Pose toPose(const ObjectPose& p)
{
  geometry_msgs::Pose pose;
  pose.position.x = p.position.x();
  pose.position.y = p.position.y();
  pose.position.z = p.position.z();
  pose.orientation.w = p.orientation.w();
  pose.orientation.x = p.orientation.x();
  pose.orientation.y = p.orientation.y();
  pose.orientation.z = p.orientation.z();
  return pose;
}

grasp_in_clutter::WorldState toMessage(const WorldState& state, const WorldModel& model, const std::string& frame_id)
{
  grasp_in_clutter::WorldState msg;
  msg.header.frame_id = frame_id;
  msg.robot_x = state.robot[kRobotX];
  msg.robot_y = state.robot[kRobotY];
  msg.robot_rotation = state.robot[kRobotRotation];
  msg.gripper_opening = state.robot[kGripperOpening];
  for (int i = 0; i < model.objectCount(); ++i)
  {
    const ObjectSpec& spec = model.scene().objects[i];
    grasp_in_clutter::ObjectState o;
    o.name = spec.name;
    o.shape = spec.shape == Shape::kBox ? o.BOX : o.CYLINDER;
    if (spec.shape == Shape::kBox)
      o.dimensions = {spec.extent_x, spec.extent_y, spec.height};
    else
      o.dimensions = {spec.radius, spec.height};
    o.pose = toPose(state.objects[i]);
    o.off_table = model.objectOffTable(state, i);
    msg.objects.push_back(o);
  }
  return msg;
}

bool fromMessage(const grasp_in_clutter::WorldState& msg, const WorldModel& model, WorldState& out,
                 std::string& problem)
{
  out.robot << msg.robot_x, msg.robot_y, msg.robot_rotation, msg.gripper_opening;
  if (!out.robot.allFinite())
  {
    problem = "the robot's joint values are not finite";
    return false;
  }
  out.objects.resize(model.objectCount());
  for (int i = 0; i < model.objectCount(); ++i)
  {
    const std::string& name = model.scene().objects[i].name;
    const grasp_in_clutter::ObjectState* found = nullptr;
    for (const auto& o : msg.objects)
      if (o.name == name) found = &o;
    if (!found)
    {
      problem = "the world state has no object '" + name + "'";
      return false;
    }
    const auto& p = found->pose;
    out.objects[i].position << p.position.x, p.position.y, p.position.z;
    out.objects[i].orientation = Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
    if (!out.objects[i].position.allFinite() || !out.objects[i].orientation.coeffs().allFinite() ||
        out.objects[i].orientation.norm() < 1e-6)
    {
      problem = "the pose of '" + name + "' is not finite";
      return false;
    }
    out.objects[i].orientation.normalize();
  }
  return true;
}

SceneRequest sceneRequestOf(const grasp_in_clutter::LoadScene::Request& req)
{
  SceneRequest r;
  r.scene_file = req.scene_file;
  r.seed = static_cast<int>(req.seed);
  r.other_objects = req.objects == 0 ? 15 : static_cast<int>(req.objects);
  r.difficult = req.difficult;
  r.uncertainty = req.uncertainty.empty() ? "none" : req.uncertainty;
  return r;
}

Scene sceneFrom(const SceneRequest& request, bool planning)
{
  if (!request.scene_file.empty()) return loadSceneFile(request.scene_file);
  RandomSceneOptions options;
  options.other_objects = request.other_objects;
  options.difficult = request.difficult;
  const Scene truth = makeRandomScene(static_cast<std::uint64_t>(request.seed), options);
  if (!planning) return truth;
  return makePlanningScene(truth, parseUncertainty(request.uncertainty), static_cast<std::uint64_t>(request.seed));
}

}  // namespace gic::ros_bridge

// Between the ROS messages and the core's types. The only place that knows both.
#pragma once

#include <geometry_msgs/Pose.h>
#include <grasp_in_clutter/LoadScene.h>
#include <grasp_in_clutter/WorldState.h>

#include <string>

#include "grasp_in_clutter/core/physics/world_model.h"
#include "grasp_in_clutter/core/physics/world_state.h"
#include "grasp_in_clutter/core/scene/scene.h"

namespace gic::ros_bridge
{

// An object's pose as a message.
geometry_msgs::Pose toPose(const ObjectPose& pose);

// A WorldState message for a core state of `model`'s scene.
grasp_in_clutter::WorldState toMessage(const WorldState& state, const WorldModel& model, const std::string& frame_id);

// The core state in `model`'s object order, from a message naming objects.
// Returns false with `problem` naming the first object the message lacks,
// or a non-finite value.
bool fromMessage(const grasp_in_clutter::WorldState& msg, const WorldModel& model, WorldState& out,
                 std::string& problem);

// The scene that nodes agree on: a scene file if given, else random paper
// scene `seed` with `other_objects` besides the target (the planning world at
// `uncertainty` when `planning`).
Scene sceneFromParameters(const std::string& scene_file, int seed, int other_objects, const std::string& uncertainty,
                          bool planning);
// A LoadScene request's other objects: 0 means the paper's 15.
inline int otherObjectsOf(unsigned objects) { return objects == 0 ? 15 : static_cast<int>(objects); }

// A name from outside (a goal, a topic) as it goes into a log line or a
// message: whole up to 64 characters, else its start and its length.
inline std::string forLog(const std::string& name)
{
  constexpr size_t kMax = 64;
  if (name.size() <= kMax) return name;
  return name.substr(0, kMax) + "... (" + std::to_string(name.size()) + " characters)";
}

// A load_scene request's uncertainty level; empty means "none".
inline std::string uncertaintyOf(const grasp_in_clutter::LoadScene::Request& req)
{
  return req.uncertainty.empty() ? "none" : req.uncertainty;
}

}  // namespace gic::ros_bridge

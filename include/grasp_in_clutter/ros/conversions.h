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

// The scene that nodes agree on, as parameters (~scene_file, ~seed,
// ~objects, ~difficult, ~uncertainty) or a LoadScene request give it.
struct SceneRequest
{
  std::string scene_file;  // a scene file; empty: a random scene
  int seed = 0;
  int other_objects = 15;   // besides the target; a request's 0 is the paper's 15
  bool difficult = false;   // the target behind a wall (random_scene.h)
  std::string uncertainty = "none";
};
SceneRequest sceneRequestOf(const grasp_in_clutter::LoadScene::Request& req);
// The scene file if given, else the random scene; the planning world at the
// request's uncertainty when `planning`.
Scene sceneFrom(const SceneRequest& request, bool planning);

// A name from outside (a goal, a topic) as it goes into a log line or a
// message: whole up to 64 characters, else its start and its length.
inline std::string forLog(const std::string& name)
{
  constexpr size_t kMax = 64;
  if (name.size() <= kMax) return name;
  return name.substr(0, kMax) + "... (" + std::to_string(name.size()) + " characters)";
}

// A load_scene request's uncertainty level; empty means "none".

}  // namespace gic::ros_bridge

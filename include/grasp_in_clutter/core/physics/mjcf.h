// The MJCF that MuJoCo loads for a scene: the table, a floor to catch what
// falls, every object with a free joint, and models/robot.xml included.
#pragma once

#include <string>

#include "grasp_in_clutter/core/physics/world_options.h"
#include "grasp_in_clutter/core/scene/scene.h"

namespace gic
{

// Contact bits: objects touch the table, the floor, the robot and each other;
// the robot and the table never touch (the gripper glides above the top).
constexpr int kContactObject = 1;
constexpr int kContactTable = 2;
constexpr int kContactRobot = 4;

// MuJoCo 2.2's fixed buffers for a scene (<size nconmax njmax>; its defaults,
// 100 and 500, overflow on a table of about 25 objects): contacts_per_object
// per object (resting on the table takes 4 with multiccd; pushed into a pack
// or between the fingers, the rest) plus kRobotContacts for the gripper, and
// 4 constraint rows per contact (a pyramidal cone of condim 3) plus
// kRobotRows for the robot's joint limits and servos.
struct ContactBuffers
{
  int contacts = 0;  // nconmax
  int rows = 0;      // njmax
};
constexpr int kRobotContacts = 16;
constexpr int kRobotRows = 20;
ContactBuffers contactBuffers(const Scene& scene, const PhysicsOptions& physics);

std::string sceneToMjcf(const Scene& scene, const PhysicsOptions& physics, const std::string& robot_mjcf_path);

}  // namespace gic

// A compiled MuJoCo model of one scene, with the addresses the rest of the
// code needs. Immutable once built and shared by every World made from it,
// so planner workers each own an mjData but never a model.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "grasp_in_clutter/core/physics/world_options.h"
#include "grasp_in_clutter/core/physics/world_state.h"
#include "grasp_in_clutter/core/scene/scene.h"

namespace gic
{

// Offsets along the gripper's forward axis from the palm centre [m], read
// from the sites of models/robot.xml.
struct GripperGeometry
{
  double palm_front = 0.0;
  double grasp_point = 0.0;
  double fingertips = 0.0;
};

class WorldModel
{
public:
  // Compiles the scene; throws InputError naming the robot MJCF if MuJoCo
  // rejects the model, or the scene's source if the scene is invalid.
  static std::shared_ptr<const WorldModel> build(const Scene& scene, const WorldOptions& options,
                                                 const std::string& scene_source = "scene");
  // The same model with object `object`'s footprint changed to `spec`'s
  // (a box's extents, a cylinder's radius; height, mass and pose kept):
  // a copy of the compiled model with the geom's size, bounding sphere and
  // the body's inertia set as the compiler sets them, so far cheaper than
  // build() (size_growth.h).
  std::shared_ptr<const WorldModel> resized(int object, const ObjectSpec& spec) const;
  ~WorldModel();
  WorldModel(const WorldModel&) = delete;
  WorldModel& operator=(const WorldModel&) = delete;

  const mjModel* model() const { return model_; }
  const Scene& scene() const { return scene_; }
  const WorldOptions& options() const { return options_; }
  const GripperGeometry& gripper() const { return gripper_; }
  int objectCount() const { return static_cast<int>(scene_.objects.size()); }
  // Index of the object named "target" (random paper scenes), or -1.
  int targetIndex() const { return target_index_; }
  // Physics steps in a control of `duration` seconds (at least one).
  int stepsFor(double duration) const;

  // The state of the scene as described: robot joints and upright objects.
  WorldState initialState() const;

  // Task predicates on a state (paper, "Simulation Results" for success).
  // The object's centre inside the gripper's pre-grasp region, upright.
  bool inPregrasp(const WorldState& state, int object) const;
  // How far the objects other than `object` reach between the fingers (palm
  // front to fingertips, across the opening): the sum over them of the
  // squared depth [m^2] by which each one's extent, as the gripper sees it
  // (a box's projection on the gripper's axes), overlaps that space. 0 when
  // clear: closing would squeeze only `object`.
  double clutterBetweenFingers(const WorldState& state, int object) const;
  // How far the gripper must move straight back along its heading [m] until
  // no object but `object` reaches between the fingers (the fingertips past
  // each one's far side, as the gripper sees it); 0 when clear.
  double backOffToClearFingers(const WorldState& state, int object) const;
  // Another object reaches between the fingers nearer the palm than
  // `object`, in line with it across the fingers, while `object` reaches
  // between them too, or to within `reach` [m] past the fingertips: going
  // on, the palm pushes the other into `object` instead of reaching it
  // (docs/notebook/levers.md, "Clutter before the target").
  bool clutterBeforeObject(const WorldState& state, int object, double reach = 0.0) const;
  bool objectOffTable(const WorldState& state, int object) const;
  // An observed state as this model holds it: an upright object (tilted less
  // than kUprightTilt) stands on its base at half its height in this model's
  // scene, whatever height the measurement gave (a mocap pivot, a scene's
  // size estimate); the planning physics would otherwise drop or lift it.
  void seatUprightObjects(WorldState& state) const;
  static constexpr double kUprightTilt = 0.3;  // rad
  bool objectToppled(const WorldState& state, int object) const;
  // Names of the objects off the table, in scene order.
  std::vector<std::string> objectsOffTable(const WorldState& state) const;

  // Addresses in qpos / qvel.
  struct ObjectAddress
  {
    int body = -1;
    int qpos = -1;  // 7: position, quaternion (w, x, y, z)
    int dof = -1;   // 6: linear, angular velocity
    int geom = -1;
  };
  const ObjectAddress& objectAddress(int object) const { return objects_[object]; }
  int robotQpos(int joint) const { return robot_qpos_[joint]; }  // x, y, rot, left, right
  int robotDof(int joint) const { return robot_dof_[joint]; }
  int fingerGeom(int side) const { return finger_geoms_[side]; }  // 0 left, 1 right

private:
  WorldModel() = default;

  mjModel* model_ = nullptr;
  Scene scene_;
  WorldOptions options_;
  GripperGeometry gripper_;
  int target_index_ = -1;
  std::vector<ObjectAddress> objects_;
  int robot_qpos_[5] = {-1, -1, -1, -1, -1};
  int robot_dof_[5] = {-1, -1, -1, -1, -1};
  int finger_geoms_[2] = {-1, -1};
};

}  // namespace gic

// Settings of the MuJoCo world and of the task predicates, read from
// config/world.yaml. Each value is a choice of ours (the paper gives none of
// them); the file says why each has the value it has.
#pragma once

#include <string>

namespace gic
{

struct PhysicsOptions
{
  double timestep = 0.01;  // s
  int solver_iterations = 20;
  double solver_tolerance = 1e-8;
  // Multi-point convex collisions: without them a cylinder on the table has
  // one contact and rocks; with them it stands still.
  bool multiccd = true;
  // Contact stiffness as MuJoCo's solref time constant [s]; MuJoCo needs it
  // to be at least twice the time step.
  double contact_timeconst = 0.02;
  // Friction of the table and the robot. Objects have contact priority over
  // both, so an object's own friction is what it slides with; between two
  // objects MuJoCo uses the larger of the two.
  double table_friction = 0.1;
  // Ours: an object faster than this [m/s] means the contact solver threw
  // it (MuJoCo 2.2's box contacts now and then eject a box at metres per
  // second); a step that does it reports a problem, so a planning rollout is
  // discarded and the execution world stops with an error. The robot moves
  // at most 0.7 m/s, so no push comes near. 0: no check.
  double max_object_speed = 0.0;
  // Ours: the most the robot's velocity servos push with, as a force [N] in
  // x and y and a torque [N m] about the vertical; 0 = no limit (the servo's
  // stall effort is then its damping times the commanded velocity).
  double servo_force_limit = 0.0;
  double servo_torque_limit = 0.0;
  // Ours: MuJoCo 2.2 keeps contacts and constraint rows in buffers of a fixed
  // size and drops what does not fit with a warning (contact or constraint
  // buffer full), so a step of a full table fails. They are sized from the
  // scene (contactBuffers in mjcf.h): this many contacts per object.
  int contacts_per_object = 12;
};

struct TaskRegionOptions
{
  // The pre-grasp region: a rectangle in the gripper frame centred on the
  // grasp_point site (models/robot.xml): the target's centre must be within
  // half_length along the fingers and half_width across them.
  double pregrasp_half_length = 0.03;
  double pregrasp_half_width = 0.02;
  // The target must also stand within this tilt [rad] to count as graspable.
  double pregrasp_max_tilt = 0.35;
  // An object is off the table when its centre leaves the table's rectangle
  // or sinks this far below the table top [m].
  double off_table_drop = 0.02;
  // An object is toppled when its own z axis is tilted more than this [rad].
  double topple_tilt = 0.785;
};

struct WorldOptions
{
  PhysicsOptions physics;
  TaskRegionOptions regions;
  // Where models/robot.xml lives; empty means the package's models/ folder.
  std::string models_dir;
};

// Reads config/world.yaml; throws InputError naming the file and the field.
// With a base, the file is an overlay: it gives only what differs from the
// base (config/world_execution_unlike.yaml over config/world.yaml).
WorldOptions loadWorldOptions(const std::string& path, const WorldOptions* base = nullptr);
// The package's models/ folder: $GIC_MODELS_DIR if set, else the source tree's.
std::string defaultModelsDir();
// The package's config/ folder: $GIC_CONFIG_DIR if set, else the source tree's.
std::string defaultConfigDir();

}  // namespace gic

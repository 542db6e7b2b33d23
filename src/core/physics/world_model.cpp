#include "grasp_in_clutter/core/physics/world_model.h"

#include <algorithm>
#include <cmath>

#include "grasp_in_clutter/core/common/errors.h"
#include "grasp_in_clutter/core/physics/mjcf.h"

namespace gic
{

namespace
{

// Holds a VFS that contains one in-memory file (MuJoCo 2.2 loads from files).
struct InMemoryFile
{
  mjVFS vfs;
  InMemoryFile(const std::string& name, const std::string& text)
  {
    mj_defaultVFS(&vfs);
    mj_makeEmptyFileVFS(&vfs, name.c_str(), static_cast<int>(text.size()));
    const int index = mj_findFileVFS(&vfs, name.c_str());
    std::copy(text.begin(), text.end(), static_cast<char*>(vfs.filedata[index]));
  }
  ~InMemoryFile() { mj_deleteVFS(&vfs); }
};

int requireId(const mjModel* m, mjtObj type, const std::string& name, const std::string& source)
{
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw InputError(source, name, "not found in the model");
  return id;
}

}  // namespace

std::shared_ptr<const WorldModel> WorldModel::build(const Scene& scene, const WorldOptions& options,
                                                    const std::string& scene_source)
{
  validateScene(scene, scene_source);
  const std::string models_dir = options.models_dir.empty() ? defaultModelsDir() : options.models_dir;
  const std::string robot_path = models_dir + "/robot.xml";

  std::shared_ptr<WorldModel> world(new WorldModel());
  world->scene_ = scene;
  world->options_ = options;
  {
    InMemoryFile file("scene.xml", sceneToMjcf(scene, options.physics, robot_path));
    char error[1024] = "";
    world->model_ = mj_loadXML("scene.xml", &file.vfs, error, sizeof error);
    if (!world->model_) throw InputError(robot_path, "MJCF", std::string("MuJoCo rejected the model: ") + error);
  }
  const mjModel* m = world->model_;

  const char* joints[5] = {"robot_x", "robot_y", "robot_rotation", "finger_left", "finger_right"};
  for (int j = 0; j < 5; ++j)
  {
    const int id = requireId(m, mjOBJ_JOINT, joints[j], robot_path);
    world->robot_qpos_[j] = m->jnt_qposadr[id];
    world->robot_dof_[j] = m->jnt_dofadr[id];
  }
  world->finger_geoms_[0] = requireId(m, mjOBJ_GEOM, "finger_left", robot_path);
  world->finger_geoms_[1] = requireId(m, mjOBJ_GEOM, "finger_right", robot_path);
  world->gripper_.palm_front = m->site_pos[3 * requireId(m, mjOBJ_SITE, "palm_front", robot_path)];
  world->gripper_.grasp_point = m->site_pos[3 * requireId(m, mjOBJ_SITE, "grasp_point", robot_path)];
  world->gripper_.fingertips = m->site_pos[3 * requireId(m, mjOBJ_SITE, "fingertips", robot_path)];

  for (const ObjectSpec& o : scene.objects)
  {
    ObjectAddress a;
    a.body = requireId(m, mjOBJ_BODY, o.name, robot_path);
    const int joint = m->body_jntadr[a.body];
    a.qpos = m->jnt_qposadr[joint];
    a.dof = m->jnt_dofadr[joint];
    a.geom = m->body_geomadr[a.body];
    world->objects_.push_back(a);
  }
  world->target_index_ = scene.indexOf("target");
  return world;
}

std::shared_ptr<const WorldModel> WorldModel::resized(int object, const ObjectSpec& spec) const
{
  std::shared_ptr<WorldModel> world(new WorldModel());
  world->scene_ = scene_;
  ObjectSpec& o = world->scene_.objects[object];
  o.extent_x = spec.extent_x, o.extent_y = spec.extent_y, o.radius = spec.radius;
  world->options_ = options_;
  world->gripper_ = gripper_;
  world->target_index_ = target_index_;
  world->objects_ = objects_;
  std::copy(std::begin(robot_qpos_), std::end(robot_qpos_), world->robot_qpos_);
  std::copy(std::begin(robot_dof_), std::end(robot_dof_), world->robot_dof_);
  std::copy(std::begin(finger_geoms_), std::end(finger_geoms_), world->finger_geoms_);
  world->model_ = mj_copyModel(nullptr, model_);
  mjModel* m = world->model_;
  const ObjectAddress& a = objects_[object];
  mjtNum* size = m->geom_size + 3 * a.geom;
  mjtNum* inertia = m->body_inertia + 3 * a.body;
  const double mass = m->body_mass[a.body];
  if (o.shape == Shape::kBox)
  {
    size[0] = 0.5 * o.extent_x, size[1] = 0.5 * o.extent_y;
    const double x = o.extent_x, y = o.extent_y, z = o.height;
    inertia[0] = mass * (y * y + z * z) / 12.0, inertia[1] = mass * (x * x + z * z) / 12.0;
    inertia[2] = mass * (x * x + y * y) / 12.0;
  }
  else
  {
    size[0] = o.radius;
    const double r = o.radius, h = o.height;
    inertia[0] = inertia[1] = mass * (3.0 * r * r + h * h) / 12.0;
    inertia[2] = 0.5 * mass * r * r;
  }
  m->geom_rbound[a.geom] = o.shape == Shape::kBox ? std::sqrt(size[0] * size[0] + size[1] * size[1] + size[2] * size[2])
                                                  : std::sqrt(size[0] * size[0] + size[1] * size[1]);
  // The constants the compiler derives from the inertias (dof_invweight0 and
  // the like, which scale the contacts' softness).
  mjData* d = mj_makeData(m);
  mj_setConst(m, d);
  mj_deleteData(d);
  return world;
}

WorldModel::~WorldModel()
{
  mj_deleteModel(model_);
}

int WorldModel::stepsFor(double duration) const
{
  return std::max(1, static_cast<int>(std::lround(duration / model_->opt.timestep)));
}

WorldState WorldModel::initialState() const
{
  WorldState state;
  state.robot << scene_.robot.x, scene_.robot.y, scene_.robot.rotation, scene_.robot.gripper;
  for (const ObjectSpec& o : scene_.objects)
  {
    ObjectPose pose;
    pose.position << o.pose.x, o.pose.y, 0.5 * o.height;
    pose.orientation = Eigen::AngleAxisd(o.pose.yaw, Eigen::Vector3d::UnitZ());
    state.objects.push_back(pose);
  }
  return state;
}

bool WorldModel::inPregrasp(const WorldState& state, int object) const
{
  const ObjectPose& pose = state.objects[object];
  const double c = std::cos(state.robot[kRobotRotation]), s = std::sin(state.robot[kRobotRotation]);
  const double dx = pose.position.x() - state.robot[kRobotX];
  const double dy = pose.position.y() - state.robot[kRobotY];
  const double forward = c * dx + s * dy - gripper_.grasp_point;
  const double lateral = -s * dx + c * dy;
  const TaskRegionOptions& r = options_.regions;
  return std::abs(forward) <= r.pregrasp_half_length && std::abs(lateral) <= r.pregrasp_half_width &&
         pose.tilt() <= r.pregrasp_max_tilt && !objectOffTable(state, object);
}

namespace
{

// An object's footprint as the gripper at `robot` sees it: its centre along
// and across the gripper's axes and its half extents on them (a box's
// projection).
struct GripperView
{
  double along, across, half_along, half_across;
};

GripperView viewFromGripper(const Eigen::Vector4d& robot, const ObjectSpec& spec, const ObjectPose& pose)
{
  const double theta = robot[kRobotRotation], c = std::cos(theta), s = std::sin(theta);
  const double dx = pose.position.x() - robot[kRobotX], dy = pose.position.y() - robot[kRobotY];
  GripperView v{c * dx + s * dy, -s * dx + c * dy, spec.radius, spec.radius};
  if (spec.shape == Shape::kBox)
  {
    const double yaw = pose.yaw() - theta;
    const double ca = std::abs(std::cos(yaw)), sa = std::abs(std::sin(yaw));
    v.half_along = 0.5 * (spec.extent_x * ca + spec.extent_y * sa);
    v.half_across = 0.5 * (spec.extent_x * sa + spec.extent_y * ca);
  }
  return v;
}

// How deep the footprint `v` reaches into the space the open fingers sweep
// (palm front to fingertips, across the opening) [m]; <= 0 when outside it.
double depthBetweenFingers(const GripperView& v, double half_opening, const GripperGeometry& gripper)
{
  const double depth_across = std::min(v.half_across + half_opening - std::abs(v.across), 2.0 * half_opening);
  const double depth_along =
      std::min(v.along + v.half_along - gripper.palm_front, gripper.fingertips - (v.along - v.half_along));
  return std::min(depth_across, depth_along);
}

}  // namespace

double WorldModel::clutterBetweenFingers(const WorldState& state, int object) const
{
  const double half_opening = 0.5 * std::max(0.0, state.robot[kGripperOpening]);
  double sum = 0.0;
  for (int i = 0; i < objectCount(); ++i)
  {
    if (i == object) continue;
    const double depth =
        depthBetweenFingers(viewFromGripper(state.robot, scene_.objects[i], state.objects[i]), half_opening, gripper_);
    if (depth > 0.0) sum += depth * depth;
  }
  return sum;
}

double WorldModel::backOffToClearFingers(const WorldState& state, int object) const
{
  const double half_opening = 0.5 * std::max(0.0, state.robot[kGripperOpening]);
  double distance = 0.0;
  for (int i = 0; i < objectCount(); ++i)
  {
    if (i == object || objectOffTable(state, i)) continue;
    const GripperView v = viewFromGripper(state.robot, scene_.objects[i], state.objects[i]);
    if (depthBetweenFingers(v, half_opening, gripper_) > 0.0)
      distance = std::max(distance, gripper_.fingertips - (v.along - v.half_along));
  }
  return distance;
}

bool WorldModel::clutterBeforeObject(const WorldState& state, int object, double reach) const
{
  const double half_opening = 0.5 * std::max(0.0, state.robot[kGripperOpening]);
  const GripperView mine = viewFromGripper(state.robot, scene_.objects[object], state.objects[object]);
  GripperGeometry reached = gripper_;  // the fingers as long as `object` needs to be reached
  reached.fingertips += std::max(0.0, reach);
  if (depthBetweenFingers(mine, half_opening, reached) <= 0.0) return false;
  for (int i = 0; i < objectCount(); ++i)
  {
    if (i == object || objectOffTable(state, i)) continue;
    const GripperView v = viewFromGripper(state.robot, scene_.objects[i], state.objects[i]);
    const bool in_line = std::abs(v.across - mine.across) < v.half_across + mine.half_across;
    if (v.along < mine.along && in_line && depthBetweenFingers(v, half_opening, gripper_) > 0.0) return true;
  }
  return false;
}

void WorldModel::seatUprightObjects(WorldState& state) const
{
  for (int i = 0; i < objectCount() && i < static_cast<int>(state.objects.size()); ++i)
    if (state.objects[i].tilt() < kUprightTilt) state.objects[i].position.z() = 0.5 * scene().objects[i].height;
}

bool WorldModel::objectOffTable(const WorldState& state, int object) const
{
  const Eigen::Vector3d& p = state.objects[object].position;
  return std::abs(p.x()) > 0.5 * scene_.table.size_x || std::abs(p.y()) > 0.5 * scene_.table.size_y ||
         p.z() < -options_.regions.off_table_drop;
}

bool WorldModel::objectToppled(const WorldState& state, int object) const
{
  return state.objects[object].tilt() > options_.regions.topple_tilt;
}

std::vector<std::string> WorldModel::objectsOffTable(const WorldState& state) const
{
  std::vector<std::string> names;
  for (int i = 0; i < objectCount(); ++i)
    if (objectOffTable(state, i)) names.push_back(scene_.objects[i].name);
  return names;
}

double ObjectPose::yaw() const
{
  const Eigen::Vector3d x_axis = orientation * Eigen::Vector3d::UnitX();
  return std::atan2(x_axis.y(), x_axis.x());
}

double ObjectPose::tilt() const
{
  const Eigen::Vector3d z_axis = orientation * Eigen::Vector3d::UnitZ();
  return std::acos(std::clamp(z_axis.z(), -1.0, 1.0));
}

}  // namespace gic

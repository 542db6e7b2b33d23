#include "grasp_in_clutter/core/physics/world.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace gic
{

namespace
{

// MuJoCo reports warnings through a global callback that prints by default;
// we count them per mjData instead (mjData::warning), so the callback only
// keeps the output quiet.
void quietWarning(const char*) {}
const bool kWarningsQuiet = []
{
  mju_user_warning = quietWarning;
  return true;
}();

template <typename T>
void copyOut(const T* from, int n, std::vector<T>& to)
{
  to.assign(from, from + n);
}

}  // namespace

World::World(std::shared_ptr<const WorldModel> model) : model_(std::move(model))
{
  (void)kWarningsQuiet;
  data_ = mj_makeData(model_->model());
  reset();
}

World::~World()
{
  mj_deleteData(data_);
}

void World::reset()
{
  mj_resetData(model(), data_);
  setState(model_->initialState());
}

WorldState World::state() const
{
  WorldState state;
  readState(state);
  return state;
}

void World::readState(WorldState& state) const
{
  const mjtNum* q = data_->qpos;
  state.robot << q[model_->robotQpos(0)], q[model_->robotQpos(1)], q[model_->robotQpos(2)],
      q[model_->robotQpos(3)] + q[model_->robotQpos(4)];
  state.objects.resize(model_->objectCount());
  for (int i = 0; i < model_->objectCount(); ++i)
  {
    const mjtNum* p = q + model_->objectAddress(i).qpos;
    state.objects[i].position << p[0], p[1], p[2];
    state.objects[i].orientation = Eigen::Quaterniond(p[3], p[4], p[5], p[6]).normalized();
  }
}

void World::setState(const WorldState& state)
{
  if (frozen_) frozen_->setFrozen({}, data_);  // first: waking moves an object, the state puts it back
  mjtNum* q = data_->qpos;
  for (int j = 0; j < 3; ++j) q[model_->robotQpos(j)] = state.robot[j];
  q[model_->robotQpos(3)] = q[model_->robotQpos(4)] = 0.5 * state.robot[kGripperOpening];
  for (int i = 0; i < model_->objectCount() && i < static_cast<int>(state.objects.size()); ++i)
  {
    mjtNum* p = q + model_->objectAddress(i).qpos;
    const ObjectPose& pose = state.objects[i];
    const Eigen::Quaterniond o = pose.orientation.normalized();
    p[0] = pose.position.x();
    p[1] = pose.position.y();
    p[2] = pose.position.z();
    p[3] = o.w();
    p[4] = o.x();
    p[5] = o.y();
    p[6] = o.z();
  }
  mju_zero(data_->qvel, model()->nv);
  mju_zero(data_->qacc_warmstart, model()->nv);
  mju_zero(data_->ctrl, model()->nu);
  // Position-controlled fingers (models/robot.xml) hold the opening they are
  // seen at. MuJoCo 2.2 keeps the activations of the last na actuators; the
  // fingers are the last two.
  const int first_act = model()->nu - model()->na;
  for (int a = std::max(first_act, 3); a < model()->nu; ++a)
    data_->act[a - first_act] = 0.5 * state.robot[kGripperOpening];
  if (frozen_) frozen_->startRollout(data_);
  followRobotVelocity();
  mj_forward(model(), data_);
}

void World::setVelocitiesFrom(const WorldState& earlier, const WorldState& now, double window)
{
  mjtNum* v = data_->qvel;
  for (int j = 0; j < 2; ++j) v[model_->robotDof(j)] = (now.robot[j] - earlier.robot[j]) / window;
  v[model_->robotDof(2)] =
      std::remainder(now.robot[kRobotRotation] - earlier.robot[kRobotRotation], 2.0 * M_PI) / window;
  const int n = std::min<int>(
      {model_->objectCount(), static_cast<int>(now.objects.size()), static_cast<int>(earlier.objects.size())});
  for (int i = 0; i < n; ++i)
  {
    mjtNum* d = v + model_->objectAddress(i).dof;
    const Eigen::Vector3d linear = (now.objects[i].position - earlier.objects[i].position) / window;
    // A free joint's angular velocity is in the body's own frame.
    const Eigen::Quaterniond q = now.objects[i].orientation.normalized();
    const Eigen::AngleAxisd turn(q * earlier.objects[i].orientation.normalized().inverse());
    const Eigen::Vector3d angular = q.inverse() * (turn.axis() * (turn.angle() / window));
    for (int k = 0; k < 3; ++k)
    {
      d[k] = linear[k];
      d[3 + k] = std::isfinite(angular[k]) ? angular[k] : 0.0;
    }
  }
  followRobotVelocity();
  mj_forward(model(), data_);
}

Snapshot World::snapshot() const
{
  Snapshot s;
  const mjModel* m = model();
  copyOut(data_->qpos, m->nq, s.qpos);
  copyOut(data_->qvel, m->nv, s.qvel);
  copyOut(data_->act, m->na, s.act);
  copyOut(data_->ctrl, m->nu, s.ctrl);
  copyOut(data_->qacc_warmstart, m->nv, s.qacc_warmstart);
  s.time = data_->time;
  if (frozen_) s.frozen = frozen_->frozen();
  return s;
}

void World::restore(const Snapshot& s)
{
  // First: waking moves an object, the snapshot puts it back.
  if (frozen_)
    frozen_->setFrozen(s.frozen, data_);
  else if (std::find(s.frozen.begin(), s.frozen.end(), 1) != s.frozen.end())
    throw std::logic_error("World::restore: a snapshot with frozen objects into a world that does not freeze");
  std::copy(s.qpos.begin(), s.qpos.end(), data_->qpos);
  std::copy(s.qvel.begin(), s.qvel.end(), data_->qvel);
  std::copy(s.act.begin(), s.act.end(), data_->act);
  std::copy(s.ctrl.begin(), s.ctrl.end(), data_->ctrl);
  std::copy(s.qacc_warmstart.begin(), s.qacc_warmstart.end(), data_->qacc_warmstart);
  data_->time = s.time;
  std::memset(data_->warning, 0, sizeof data_->warning);
  if (frozen_) frozen_->startRollout(data_);
  mj_forward(model(), data_);
  // mj_forward re-normalizes quaternions in qpos (a last-bit change) and its
  // constraint solver overwrites the warm start: put both back so the next
  // mj_step starts exactly where the original did.
  std::copy(s.qpos.begin(), s.qpos.end(), data_->qpos);
  std::copy(s.qacc_warmstart.begin(), s.qacc_warmstart.end(), data_->qacc_warmstart);
  followRobotVelocity();
}

void World::enableFreezing(double margin)
{
  if (noise_beta_ > 0.0) throw std::logic_error("World::enableFreezing: an execution world (noise) does not freeze");
  frozen_ = std::make_unique<FrozenObjects>(*model_, margin);
  setState(state());
}

void World::freezeOutOfReach()
{
  if (!frozen_) throw std::logic_error("World::freezeOutOfReach: enableFreezing first");
  frozen_->freezeOutOfReach(data_);
}

void World::setVelocityNoise(double beta, std::uint64_t seed)
{
  if (frozen_ && beta > 0.0) throw std::logic_error("World::setVelocityNoise: a world that freezes is noise-free");
  noise_beta_ = beta;
  noise_rng_ = Rng(seed);
}

void World::limitCommandsAsTheBase(const VelocityLimits& limits, const GripperInBase& mount)
{
  base_ = BaseLimiter{limits, mount, BaseTwist{}};
  followRobotVelocity();
}

void World::followRobotVelocity()
{
  if (!base_) return;
  const mjtNum* v = data_->qvel;
  const Eigen::Vector3d gripper(v[model_->robotDof(0)], v[model_->robotDof(1)], v[model_->robotDof(2)]);
  base_->output = gripperToBaseTwist(gripper, data_->qpos[model_->robotQpos(kRobotRotation)] - base_->mount.yaw,
                                     base_->mount);
}

Control World::baseLimited(const Control& u)
{
  const double base_theta = data_->qpos[model_->robotQpos(kRobotRotation)] - base_->mount.yaw;
  Control limited = u;
  limited.head<3>() = limitGripperVelocity(u.head<3>(), base_theta, base_->mount, base_->limits, base_->output,
                                           model()->opt.timestep);
  return limited;
}

void World::setControl(const Control& u)
{
  // ctrl: x, y, rotation velocities; each finger takes half the opening rate.
  data_->ctrl[0] = u[kRobotX];
  data_->ctrl[1] = u[kRobotY];
  data_->ctrl[2] = u[kRobotRotation];
  data_->ctrl[3] = data_->ctrl[4] = 0.5 * u[kGripperOpening];
}

void World::limitServoEffort(const Control& u)
{
  const PhysicsOptions& physics = model_->options().physics;
  const mjModel* m = model();
  for (int j = 0; j < 3; ++j)
  {
    const double limit = j == kRobotRotation ? physics.servo_torque_limit : physics.servo_force_limit;
    if (!(limit > 0.0)) continue;
    // The servo (models/robot.xml) is a motor gear * ctrl against the joint's
    // damping B, which MuJoCo's Euler step treats implicitly: its effort is
    // gear * ctrl - B * qvel. Keep the damping (stable for any B) and move
    // the motor term so that this effort, at the velocity the step starts
    // with, is at most the limit: a blocked joint then pushes with the limit,
    // not with B times the command.
    const int dof = model_->robotDof(j);
    const double gear = m->actuator_gear[6 * j], damping_force = m->dof_damping[dof] * data_->qvel[dof];
    data_->ctrl[j] = (damping_force + std::clamp(gear * u[j] - damping_force, -limit, limit)) / gear;
  }
}

void World::addVelocityNoise()
{
  mjtNum* v = data_->qvel;
  for (int j = 0; j < 3; ++j) v[model_->robotDof(j)] += noise_rng_.gaussian(0.0, noise_beta_);
  for (int i = 0; i < model_->objectCount(); ++i)
  {
    mjtNum* w = v + model_->objectAddress(i).dof;
    for (int k = 0; k < 6; ++k) w[k] += noise_rng_.gaussian(0.0, noise_beta_);
  }
}

std::optional<std::string> World::findProblem() const
{
  for (int w = 0; w < mjNWARNING; ++w)
    if (data_->warning[w].number > 0)
      return "MuJoCo warning " + std::to_string(w) + " (see mjtWarning) at t = " + std::to_string(data_->time) + " s";
  for (int i = 0; i < model_->objectCount(); ++i)
  {
    const mjtNum* p = data_->qpos + model_->objectAddress(i).qpos;
    for (int k = 0; k < 7; ++k)
      if (!std::isfinite(p[k])) return "the pose of '" + model_->scene().objects[i].name + "' is not finite";
  }
  for (int j = 0; j < 5; ++j)
    if (!std::isfinite(data_->qpos[model_->robotQpos(j)])) return "a robot joint value is not finite";
  const double max_speed = model_->options().physics.max_object_speed;
  if (max_speed > 0.0)
    for (int i = 0; i < model_->objectCount(); ++i)
    {
      const mjtNum* v = data_->qvel + model_->objectAddress(i).dof;  // free joint: linear first
      const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (speed > max_speed)
        return "'" + model_->scene().objects[i].name + "' moved at " + std::to_string(speed) +
               " m/s at t = " + std::to_string(data_->time) + " s: a contact glitch (physics.max_object_speed)";
    }
  return std::nullopt;
}

StepResult World::step(const Control& u, double duration)
{
  return stepPhysics(u, model_->stepsFor(duration));
}

StepResult World::stepPhysics(const Control& u, int steps)
{
  StepResult result;
  for (int k = 0; k < 4; ++k)
    if (!std::isfinite(u[k]))
    {
      result.ok = false;
      result.problem = "the control is not finite";
      return result;
    }
  setControl(u);
  const PhysicsOptions& physics = model_->options().physics;
  const bool limited = physics.servo_force_limit > 0.0 || physics.servo_torque_limit > 0.0;
  for (int s = 0; s < steps; ++s)
  {
    const Control applied = base_ ? baseLimited(u) : u;
    if (base_) setControl(applied);
    if (limited) limitServoEffort(applied);
    mj_step(model(), data_);
    ++contacts_.steps;
    contacts_.contacts += data_->ncon;
    if (noise_beta_ > 0.0) addVelocityNoise();
    if (frozen_) frozen_->afterStep(data_);
    if (auto problem = findProblem())
    {
      result.ok = false;
      result.problem = *problem;
      return result;
    }
  }
  return result;
}

bool World::fingersTouch(int object) const
{
  const int geom = model_->objectAddress(object).geom;
  bool touch[2] = {false, false};
  for (int c = 0; c < data_->ncon; ++c)
  {
    const mjContact& contact = data_->contact[c];
    for (int side = 0; side < 2; ++side)
    {
      const int finger = model_->fingerGeom(side);
      if ((contact.geom1 == finger && contact.geom2 == geom) || (contact.geom2 == finger && contact.geom1 == geom))
        touch[side] = true;
    }
  }
  return touch[0] && touch[1];
}

bool World::closeGripper(int object, const Control& closing, double duration)
{
  constexpr int kWindow = 10;
  const int steps = std::max(kWindow, model_->stepsFor(duration));
  if (!stepPhysics(closing, steps - kWindow).ok) return false;
  int touching = 0;
  for (int s = 0; s < kWindow; ++s)
  {
    if (!stepPhysics(closing, 1).ok) return false;
    touching += fingersTouch(object);
  }
  return touching > kWindow / 2;
}

}  // namespace gic

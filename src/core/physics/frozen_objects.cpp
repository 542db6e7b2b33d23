#include "grasp_in_clutter/core/physics/frozen_objects.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gic
{

namespace
{

// An awake object counts as moving once it is this far from where the
// rollout started [m], or turned this much [rad] (a box turning on the spot
// sweeps its corners): resting objects creep less than that over a horizon.
constexpr double kMoved = 0.001;
constexpr double kTurned = 0.01;
// Only an object this close to upright [rad] is stood at its resting height
// when it wakes; one leaning on another keeps its pose.
constexpr double kStandingTilt = 0.02;
// An awake object is at rest while slower than these [m/s, rad/s] (resting
// objects creep at 1e-4 m/s); after this many steps at rest in a row it may
// freeze again, so that one turning point of a rocking object does not.
constexpr double kRestSpeed = 1e-3;
constexpr double kRestTurnRate = 1e-2;
constexpr int kRestSteps = 5;
// It freezes again only with no moving body within this many margins, so
// that an object at the margin's edge does not wake and freeze by turns.
constexpr double kFreezeAgainMargins = 2.0;

double tiltOf(const mjtNum* qpos)
{
  const Eigen::Quaterniond q(qpos[3], qpos[4], qpos[5], qpos[6]);
  return std::acos(std::clamp((q.normalized() * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0));
}

}  // namespace

FrozenObjects::FrozenObjects(const WorldModel& world, double margin) : world_(world), margin_(margin)
{
  const mjModel* shared = world.model();
  const double step_reach = world.options().physics.max_object_speed * shared->opt.timestep;
  if (!(margin > 0.0) || margin < step_reach)
    throw std::invalid_argument("pbsto.freeze_margin: " + std::to_string(margin) +
                                " m is less than a body can move in one physics step (physics.max_object_speed x "
                                "timestep = " +
                                std::to_string(step_reach) + " m)");
  model_ = mj_copyModel(nullptr, shared);
  std::vector<int> body_object(shared->nbody, -1);
  for (int i = 0; i < world.objectCount(); ++i) body_object[world.objectAddress(i).body] = i;
  geom_object_.assign(shared->ngeom, -1);
  for (int g = 0; g < shared->ngeom; ++g)
  {
    const int body = shared->geom_bodyid[g];
    geom_object_[g] = body_object[body];
    if (body != 0 && body_object[body] < 0) robot_geoms_.push_back(g);
  }
  const int n = world.objectCount();
  frozen_.assign(n, 0);
  rest_steps_.assign(n, 0);
  touches_.assign(n, 0);
  start_pose_.assign(7 * n, 0.0);
  measureRestingHeights();
}

// An object stands on the table a little lower than half its height: the
// contacts are soft. Measured once, on the scene's initial state settled for a
// second, so that an upright object woken later stands where the full model
// would have let it settle.
void FrozenObjects::measureRestingHeights()
{
  mjData* d = mj_makeData(model_);
  const WorldState initial = world_.initialState();
  mj_resetData(model_, d);
  for (int j = 0; j < 3; ++j) d->qpos[world_.robotQpos(j)] = initial.robot[j];
  d->qpos[world_.robotQpos(3)] = d->qpos[world_.robotQpos(4)] = 0.5 * initial.robot[kGripperOpening];
  for (int i = 0; i < world_.objectCount(); ++i)
  {
    mjtNum* p = d->qpos + world_.objectAddress(i).qpos;
    const ObjectPose& pose = initial.objects[i];
    p[0] = pose.position.x(), p[1] = pose.position.y(), p[2] = pose.position.z();
    p[3] = pose.orientation.w(), p[4] = pose.orientation.x(), p[5] = pose.orientation.y(), p[6] = pose.orientation.z();
  }
  const int steps = world_.stepsFor(1.0);
  for (int s = 0; s < steps; ++s) mj_step(model_, d);
  resting_height_.resize(world_.objectCount());
  for (int i = 0; i < world_.objectCount(); ++i) resting_height_[i] = d->qpos[world_.objectAddress(i).qpos + 2];
  mj_deleteData(d);
}

FrozenObjects::~FrozenObjects()
{
  mj_deleteModel(model_);
}

double FrozenObjects::planarExtent(const mjData* d, int geom) const
{
  const mjtNum* size = model_->geom_size + 3 * geom;
  const mjtNum* R = d->geom_xmat + 9 * geom;  // row-major: column j is the geom's axis j
  const auto horizontal = [&](int axis) { return std::hypot(R[axis], R[3 + axis]); };
  switch (model_->geom_type[geom])
  {
    case mjGEOM_SPHERE: return size[0];
    case mjGEOM_CAPSULE:
    case mjGEOM_CYLINDER: return size[0] + size[1] * horizontal(2);
    case mjGEOM_BOX:
    {
      double farthest = 0.0;  // over the corners (+-1, +-1, +-1), by symmetry four
      for (int s1 = -1; s1 <= 1; s1 += 2)
        for (int s2 = -1; s2 <= 1; s2 += 2)
        {
          const double x = size[0] * R[0] + s1 * size[1] * R[1] + s2 * size[2] * R[2];
          const double y = size[0] * R[3] + s1 * size[1] * R[4] + s2 * size[2] * R[5];
          farthest = std::max(farthest, std::hypot(x, y));
        }
      return farthest;
    }
    default: return model_->geom_rbound[geom];
  }
}

void FrozenObjects::freeze(int object, mjData* d)
{
  const WorldModel::ObjectAddress& a = world_.objectAddress(object);
  const int first = model_->body_geomadr[a.body], count = model_->body_geomnum[a.body];
  for (int g = first; g < first + count; ++g) model_->geom_contype[g] = model_->geom_conaffinity[g] = 0;
  // Its weight held: it stays where it rests, as it would on the table.
  const double mass = model_->body_subtreemass[a.body];
  for (int k = 0; k < 3; ++k) d->xfrc_applied[6 * a.body + k] = -mass * model_->opt.gravity[k];
  for (int k = 0; k < 6; ++k) d->qvel[a.dof + k] = 0.0;
  frozen_count_ += !frozen_[object];
  frozen_[object] = 1;
}

void FrozenObjects::wake(int object, mjData* d)
{
  const WorldModel::ObjectAddress& a = world_.objectAddress(object);
  const mjModel* shared = world_.model();
  const int first = model_->body_geomadr[a.body], count = model_->body_geomnum[a.body];
  for (int g = first; g < first + count; ++g)
  {
    model_->geom_contype[g] = shared->geom_contype[g];
    model_->geom_conaffinity[g] = shared->geom_conaffinity[g];
  }
  for (int k = 0; k < 6; ++k) d->xfrc_applied[6 * a.body + k] = 0.0;
  // Upright, it has been at rest all along: it stands at its settled height.
  mjtNum* p = d->qpos + a.qpos;
  if (tiltOf(p) < kStandingTilt) p[2] = resting_height_[object];
  frozen_count_ -= frozen_[object];
  frozen_[object] = 0;
  rest_steps_[object] = 0;
}

void FrozenObjects::startRollout(const mjData* d)
{
  std::fill(rest_steps_.begin(), rest_steps_.end(), 0);
  for (int i = 0; i < world_.objectCount(); ++i)
  {
    const mjtNum* p = d->qpos + world_.objectAddress(i).qpos;
    std::copy(p, p + 7, start_pose_.begin() + 7 * i);
  }
}

void FrozenObjects::freezeOutOfReach(mjData* d)
{
  for (int i = 0; i < world_.objectCount(); ++i)
    if (!frozen_[i]) freeze(i, d);
  startRollout(d);
  // Only what the gripper reaches wakes; those keep their pose as given.
  std::vector<double> z(world_.objectCount());
  for (int i = 0; i < world_.objectCount(); ++i) z[i] = d->qpos[world_.objectAddress(i).qpos + 2];
  findMovers(d);
  wakeNear(d);
  for (int i = 0; i < world_.objectCount(); ++i)
    if (!frozen_[i]) d->qpos[world_.objectAddress(i).qpos + 2] = z[i];
}

// Every object is frozen or woken again, not only those whose flag changes:
// the flags kept here need not be what `d` holds. MuJoCo resets the data of
// a step that blows up (mj_checkAcc: mj_resetData, the held weights with it),
// and a world whose last rollout did so would otherwise start the next one
// with frozen objects unheld: its rollouts would depend on what it ran before.
void FrozenObjects::setFrozen(const std::vector<char>& frozen, mjData* d)
{
  for (int i = 0; i < world_.objectCount(); ++i)
  {
    if (i < static_cast<int>(frozen.size()) && frozen[i])
      freeze(i, d);
    else
      wake(i, d);
  }
}

void FrozenObjects::afterStep(mjData* d)
{
  findMovers(d);
  wakeNear(d);
  freezeResting(d);
}

// The robot's geoms, and those of every awake object that has moved since the
// rollout started.
void FrozenObjects::findMovers(const mjData* d)
{
  movers_.clear();
  for (int g : robot_geoms_) movers_.push_back({d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], planarExtent(d, g), -1});
  for (int i = 0; i < world_.objectCount(); ++i)
  {
    if (frozen_[i]) continue;
    const WorldModel::ObjectAddress& a = world_.objectAddress(i);
    const mjtNum* p = d->qpos + a.qpos;
    const double* s = start_pose_.data() + 7 * i;
    const double moved = std::sqrt((p[0] - s[0]) * (p[0] - s[0]) + (p[1] - s[1]) * (p[1] - s[1]) + (p[2] - s[2]) * (p[2] - s[2]));
    // The angle between the two orientations: 2 acos |<q, q_start>|.
    const double dot = std::abs(p[3] * s[3] + p[4] * s[4] + p[5] * s[5] + p[6] * s[6]);
    const double turned = 2.0 * std::acos(std::min(1.0, dot));
    if (moved < kMoved && turned < kTurned) continue;
    const int first = model_->body_geomadr[a.body], count = model_->body_geomnum[a.body];
    for (int g = first; g < first + count; ++g)
      movers_.push_back({d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], planarExtent(d, g), i});
  }
}

bool FrozenObjects::nearMover(int object, const mjData* d, double margin) const
{
  const int body = world_.objectAddress(object).body;
  const int first = model_->body_geomadr[body], count = model_->body_geomnum[body];
  for (int g = first; g < first + count; ++g)
  {
    const double extent = planarExtent(d, g) + margin;
    for (const Mover& m : movers_)
      if (m.object != object &&
          std::hypot(m.x - d->geom_xpos[3 * g], m.y - d->geom_xpos[3 * g + 1]) < m.extent + extent)
        return true;
  }
  return false;
}

// A woken object is not a mover until it has moved: one pass is enough.
void FrozenObjects::wakeNear(mjData* d)
{
  if (frozen_count_ == 0) return;
  for (int i = 0; i < world_.objectCount(); ++i)
    if (frozen_[i] && nearMover(i, d, margin_)) wake(i, d);
}

// The contacts are those of the step's start, as the solver used them.
void FrozenObjects::freezeResting(mjData* d)
{
  std::fill(touches_.begin(), touches_.end(), 0);
  for (int c = 0; c < d->ncon; ++c)
  {
    const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
    const int o1 = geom_object_[g1], o2 = geom_object_[g2];
    if (o1 >= 0 && model_->geom_bodyid[g2] != 0) touches_[o1] = 1;
    if (o2 >= 0 && model_->geom_bodyid[g1] != 0) touches_[o2] = 1;
  }
  for (int i = 0; i < world_.objectCount(); ++i)
  {
    if (frozen_[i]) continue;
    const WorldModel::ObjectAddress& a = world_.objectAddress(i);
    const mjtNum* v = d->qvel + a.dof;
    const bool at_rest = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) < kRestSpeed &&
                         std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]) < kRestTurnRate;
    rest_steps_[i] = at_rest ? rest_steps_[i] + 1 : 0;
    if (rest_steps_[i] < kRestSteps || touches_[i] || tiltOf(d->qpos + a.qpos) >= kStandingTilt) continue;
    if (!nearMover(i, d, kFreezeAgainMargins * margin_)) freeze(i, d);
  }
}

}  // namespace gic

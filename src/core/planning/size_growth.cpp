#include "grasp_in_clutter/core/planning/size_growth.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace gic
{

namespace
{

constexpr int kFitBisections = 12;  // to 1/4096 of the step: far below a millimetre
constexpr double kLeastGrowth = 1e-4;  // m: a fit this tight is not worth a new model

// A box's growth goes to its sides as the missed motion lies along them, in
// its own frame: the face that met the unseen contact is the one too short.
struct Share
{
  double x = 1.0, y = 1.0;
};

Share shareAlong(const ObjectSpec& o, const Eigen::Vector2d& missed, double yaw)
{
  if (o.shape != Shape::kBox) return {};
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double along_x = std::abs(c * missed.x() + s * missed.y()), along_y = std::abs(-s * missed.x() + c * missed.y());
  if (!(along_x + along_y > 0.0)) return {};
  return {along_x / (along_x + along_y), along_y / (along_x + along_y)};
}

ObjectSpec grown(ObjectSpec o, double growth, const Share& share)
{
  if (o.shape == Shape::kBox)
  {
    o.extent_x += share.x * growth;
    o.extent_y += share.y * growth;
  }
  else
  {
    o.radius += 0.5 * growth;
  }
  return o;
}

ObjectSpec at(ObjectSpec spec, const ObjectPose& pose)
{
  spec.pose = {pose.position.x(), pose.position.y(), pose.yaw()};
  return spec;
}

double planarDistance(const ObjectPose& a, const ObjectPose& b)
{
  return (a.position - b.position).head<2>().norm();
}

// How far the object's footprint (its planar circumcircle) ends from the
// path the gripper took during the action [m].
double distanceFromGripperPath(const ObjectSpec& o, const ObjectPose& pose, const WorldState& before,
                               const WorldState& after)
{
  const Eigen::Vector2d a = before.robot.head<2>(), ab = after.robot.head<2>() - a;
  const Eigen::Vector2d p = pose.position.head<2>();
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  const double circumradius = o.shape == Shape::kBox ? 0.5 * std::hypot(o.extent_x, o.extent_y) : o.radius;
  return (p - a - t * ab).norm() - circumradius;
}

}  // namespace

SizeGrowth::SizeGrowth(std::shared_ptr<const WorldModel> model, double freeze_margin,
                       const std::optional<BaseConfig>& base, double max_growth)
  : first_(model), model_(std::move(model)), freeze_margin_(freeze_margin), base_(base), max_growth_(max_growth)
{
  if (!(max_growth_ > 0.0)) throw std::invalid_argument("replan.size_growth must be positive to grow sizes");
  replayIn(model_);
}

void SizeGrowth::replayIn(std::shared_ptr<const WorldModel> model)
{
  replay_ = std::make_unique<World>(std::move(model));
  if (freeze_margin_ > 0.0) replay_->enableFreezing(freeze_margin_);
  if (base_) replay_->limitCommandsAsTheBase(base_->limits, base_->mount);
}

SizeGrowth::Update SizeGrowth::observe(const WorldState& before, const Control& u, double duration,
                                       const WorldState& after)
{
  Update update;
  const int n = static_cast<int>(model_->scene().objects.size());
  std::vector<bool> grown_now(n, false);
  bool replayed = false;
  WorldState predicted;
  while (true)
  {
    if (!replayed)
    {
      ++update.rollout_actions;
      replay_->setState(before);
      if (!replay_->stepPhysics(u, model_->stepsFor(duration)).ok) break;
      predicted = replay_->state();
      replayed = true;
    }
    const Scene& scene = model_->scene();
    // The surprised object nearest the gripper's path, of those not yet
    // grown: the head of a chain of pushes, the chain explained outward.
    int head = -1;
    double head_distance = 0.0, head_missed = 0.0;
    for (int i = 0; i < n; ++i)
    {
      if (grown_now[i] || after.objects[i].tilt() >= WorldModel::kUprightTilt) continue;  // a fallen object's footprint is not its base
      const double missed = planarDistance(after.objects[i], before.objects[i]) -
                            planarDistance(predicted.objects[i], before.objects[i]);
      if (!(missed > kSurprise)) continue;  // NaN too
      const double distance = distanceFromGripperPath(scene.objects[i], after.objects[i], before, after);
      if (head >= 0 && !(distance < head_distance)) continue;
      head = i;
      head_distance = distance;
      head_missed = missed;
    }
    if (head < 0) break;
    const int i = head;
    grown_now[i] = true;
    const auto fits = [&](const ObjectSpec& o)
    {
      for (int k = 0; k < n; ++k)
        if (k != i && footprintsOverlap(at(o, after.objects[i]), at(scene.objects[k], after.objects[k]))) return false;
      return true;
    };
    const Share share = shareAlong(
        scene.objects[i], (after.objects[i].position - predicted.objects[i].position).head<2>(), after.objects[i].yaw());
    // A face moves by half its side's growth: the side grows twice the motion missed.
    double growth = std::min(max_growth_, 2.0 * head_missed);
    if (!fits(grown(scene.objects[i], growth, share)))
    {
      double lo = 0.0, hi = growth;  // the original fits: the observed poses do not overlap
      for (int k = 0; k < kFitBisections; ++k)
      {
        const double mid = 0.5 * (lo + hi);
        (fits(grown(scene.objects[i], mid, share)) ? lo : hi) = mid;
      }
      growth = lo;
    }
    if (growth < kLeastGrowth) continue;
    model_ = model_->resized(i, grown(scene.objects[i], growth, share));
    replayIn(model_);
    update.model = model_;
    replayed = false;  // the chain's next link is judged on the grown world
  }
  return update;
}

}  // namespace gic

#include "grasp_in_clutter/core/planning/cost.h"

#include <algorithm>
#include <cmath>

namespace gic
{

namespace
{
constexpr double kMaxEdgeExponent = 100.0;  // e^100 ~ 1e43
}  // namespace

CostModel::CostModel(const WorldModel& model, const CostWeights& weights, int target)
  : model_(&model),
    weights_(weights),
    target_(target),
    half_x_(0.5 * model.scene().table.size_x),
    half_y_(0.5 * model.scene().table.size_y)
{
}

Eigen::Vector2d CostModel::graspPoint(const WorldState& x) const
{
  const double theta = x.robot[kRobotRotation];
  const double reach = model_->gripper().grasp_point;
  return {x.robot[kRobotX] + reach * std::cos(theta), x.robot[kRobotY] + reach * std::sin(theta)};
}

double CostModel::goalDistance(const WorldState& x) const
{
  return (x.objects[target_].position.head<2>() - graspPoint(x)).norm();
}

double CostModel::goalAngle(const WorldState& x) const
{
  const Eigen::Vector2d to_target = x.objects[target_].position.head<2>() - x.robot.head<2>();
  const double bearing = std::atan2(to_target.y(), to_target.x());
  return std::abs(std::remainder(bearing - x.robot[kRobotRotation], 2.0 * M_PI));
}

double CostModel::goal(const WorldState& x) const
{
  const double d = goalDistance(x), phi = goalAngle(x);
  return d * d + weights_.w_phi * phi * phi;
}

double CostModel::disturbance(const WorldState& x_t, const WorldState& x_next) const
{
  double sum = 0.0;
  for (size_t i = 0; i < x_t.objects.size(); ++i)
    if (static_cast<int>(i) != target_) sum += (x_next.objects[i].position - x_t.objects[i].position).squaredNorm();
  return sum;
}

double CostModel::edgeDistance(const Eigen::Vector3d& p) const
{
  return std::min(half_x_ - std::abs(p.x()), half_y_ - std::abs(p.y()));
}

bool CostModel::inSafeZone(const Eigen::Vector3d& p) const
{
  return edgeDistance(p) >= weights_.safe_zone_margin;
}

double CostModel::edge(const WorldState& x_t, const WorldState& x_next) const
{
  double sum = 0.0;
  for (size_t i = 0; i < x_t.objects.size(); ++i)
  {
    const Eigen::Vector3d& p = x_next.objects[i].position;
    if (inSafeZone(p)) continue;
    const double pushed = (p.head<2>() - x_t.objects[i].position.head<2>()).norm();
    // Capped so that an object pushed far costs a huge but finite amount.
    sum += std::expm1(std::min(weights_.k * pushed, kMaxEdgeExponent));
  }
  return sum;
}

double CostModel::acceleration(const Control& u_previous, const Control& u)
{
  return (u - u_previous).squaredNorm();
}

void CostModel::observeClutter(const WorldState& x_0)
{
  if (weights_.w_detour > 0.0) field_.build(*model_, x_0, target_, weights_.w_detour);
}

double CostModel::planningTerminal(const WorldState& x_final) const
{
  double cost = terminal(x_final);
  if (field_.built())
  {
    const double d = goalDistance(x_final), detour = field_.detour(graspPoint(x_final));
    cost += weights_.w_g * detour * (2.0 * d + detour);  // w_g ((d + detour)^2 - d^2)
  }
  if (weights_.w_clear > 0.0) cost += weights_.w_clear * model_->clutterBetweenFingers(x_final, target_);
  return cost;
}

double CostModel::step(const Control& u_previous, const Control& u, const WorldState& x_t,
                       const WorldState& x_next) const
{
  return weights_.w_a * acceleration(u_previous, u) + weights_.w_d * disturbance(x_t, x_next) +
         weights_.w_e * edge(x_t, x_next);
}

}  // namespace gic

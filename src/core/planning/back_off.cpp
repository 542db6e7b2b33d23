#include "grasp_in_clutter/core/planning/back_off.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace gic
{

Control backAlongHeading(const WorldState& x, double speed)
{
  const double heading = x.robot[kRobotRotation];
  return Control(-speed * std::cos(heading), -speed * std::sin(heading), 0.0, 0.0);
}

namespace
{

// The distances to try, farthest first.
std::vector<double> backOffDistances(const Pbsto& planner, const WorldState& x)
{
  const FeasibilityOptions& f = planner.options().feasibility;
  constexpr double kClearance = 0.01;  // m between the fingertips and the object left behind
  double planned = f.backoff_distance;
  if (f.backoff_clear_distance > 0.0)
  {
    const double clear = planner.model().backOffToClearFingers(x, planner.cost().target());
    if (clear > 0.0) planned = std::max(planned, std::min(clear + kClearance, f.backoff_clear_distance));
  }
  std::vector<double> distances = {planned};
  for (double fraction : {1.0, 0.5, 0.25})
    if (fraction * f.backoff_distance < distances.back())
      distances.push_back(fraction * f.backoff_distance);
  return distances;
}

// The back-off from x to `end` fails the task (an object off the table, the
// target toppled) or pushes an object more than 1 cm and leaves it outside
// the safe zone (c_e's), where the next push may drop it.
bool pushesToTheEdge(const Pbsto& planner, const WorldState& x, const WorldState& end)
{
  constexpr double kPushed = 0.01;  // m
  if (planner.task().forbids(end)) return true;
  for (size_t i = 0; i < end.objects.size(); ++i)
  {
    const Eigen::Vector3d& p = end.objects[i].position;
    if (!planner.cost().inSafeZone(p) && (p - x.objects[i].position).head<2>().norm() > kPushed) return true;
  }
  return false;
}

}  // namespace

Control backOffControl(const Pbsto& planner, ActionPredictor& predictor, const WorldState& x)
{
  const double dt = planner.options().pbsto.control_duration;
  const std::vector<double> distances = backOffDistances(planner, x);
  // A state that already predicts a failure says nothing of the back-off.
  if (planner.task().forbids(x)) return backAlongHeading(x, distances.front() / dt);
  for (double distance : distances)
  {
    const Control u = backAlongHeading(x, distance / dt);
    if (!pushesToTheEdge(planner, x, predictor.predict(x, u, dt))) return u;
  }
  return backAlongHeading(x, distances.back() / dt);
}

}  // namespace gic

#include "grasp_in_clutter/core/scene/uncertainty.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "grasp_in_clutter/core/common/rng.h"

namespace gic
{

namespace
{

std::string text(double x)
{
  std::ostringstream s;
  s << x;
  return s.str();
}

// A multiplier of a level's name: a non-negative number up to kMaxMultiplier.
double multiplier(const std::string& figure, const std::string& level)
{
  size_t used = 0;
  double m = std::nan("");
  try
  {
    m = std::stod(figure, &used);
  }
  catch (const std::exception&)
  {
    used = 0;
  }
  if (used == 0 || used != figure.size() || !(m >= 0.0))
    throw std::invalid_argument("uncertainty level '" + level + "': '" + figure + "' is not a multiplier (a number >= 0)");
  if (m > kMaxMultiplier)
    throw std::invalid_argument("uncertainty level '" + level + "': " + figure + " times the low level's noise is more than " +
                                text(kMaxMultiplier) + " times");
  return m;
}

}  // namespace

Uncertainty parseUncertainty(const std::string& name)
{
  const std::string kVar = "var-";
  const bool variance = name.rfind(kVar, 0) == 0;
  const std::string rest = variance ? name.substr(kVar.size()) : name;
  Uncertainty u;
  if (rest == "none") u = Uncertainty::none();
  else if (rest == "low") u = Uncertainty::low();
  else if (rest == "medium") u = Uncertainty::medium();
  else if (rest == "high") u = Uncertainty::high();
  else if (rest.size() > 1 && rest[0] == 'x')
    u.planning = u.execution = multiplier(rest.substr(1), name);
  else if (rest.size() > 3 && rest[0] == 'p' && rest.find('e') != std::string::npos)
  {
    const size_t e = rest.find('e');
    u.planning = multiplier(rest.substr(1, e - 1), name);
    u.execution = multiplier(rest.substr(e + 1), name);
  }
  else
    throw std::invalid_argument("unknown uncertainty level '" + name +
                                "' (none, low, medium, high, x<M>, p<M>e<N>, or var- before any of them)");
  u.name = name;
  u.reading = variance ? NoiseReading::kVariance : NoiseReading::kStandardDeviation;
  const double beta = u.executionVelocityNoise();
  if (beta > kMaxExecutionVelocityNoise * (1.0 + 1e-9))  // x12 is exactly at the bound
    throw std::invalid_argument("uncertainty level '" + name + "': Eq. (3)'s velocity noise of " + text(beta) +
                                " m/s per physics step is more than a table can hold (at most " +
                                text(kMaxExecutionVelocityNoise) +
                                " m/s, x12's: above it objects standing still slide off the table)");
  return u;
}

double Uncertainty::deviation(double figure, double m) const
{
  return reading == NoiseReading::kVariance ? std::sqrt(m * figure) : m * figure;
}

double Uncertainty::executionVelocityNoise() const
{
  return deviation(0.003, execution);
}

Scene makePlanningScene(const Scene& execution_scene, const Uncertainty& level, std::uint64_t seed,
                        const PlanningNoise& noise)
{
  const double m = level.planning;
  Scene planning = execution_scene;
  if (m == 0.0) return planning;
  const double position_sd = level.deviation(noise.position, m);
  const double table_holds = std::min(planning.table.size_x, planning.table.size_y) / 6.0;
  if (position_sd > table_holds * (1.0 + 1e-9))  // x20 is exactly at the bound
  {
    std::ostringstream e;
    e << "uncertainty level '" << level.name << "': a pose noise of " << text(position_sd)
      << " m (standard deviation) is more than the " << text(planning.table.size_x) << " m x "
      << text(planning.table.size_y) << " m table can hold (at most " << text(table_holds)
      << " m: three standard deviations within half its shorter side)";
    throw std::invalid_argument(e.str());
  }
  const double size_sd = level.deviation(noise.size, m), mass_sd = level.deviation(noise.mass, m),
               friction_sd = level.deviation(noise.friction, m), yaw_sd = level.deviation(noise.yaw, m);
  Rng rng(seed);
  auto size = [&](double value) { return std::max(noise.min_size, rng.gaussian(value, size_sd)); };
  for (size_t i = 0; i < planning.objects.size(); ++i)
  {
    const ObjectSpec truth = execution_scene.objects[i];
    ObjectSpec& o = planning.objects[i];
    bool placed = false;
    for (int attempt = 0; attempt < noise.max_redraws && !placed; ++attempt)
    {
      o = truth;
      if (o.shape == Shape::kBox)
      {
        o.extent_x = size(truth.extent_x);
        o.extent_y = size(truth.extent_y);
      }
      else
      {
        o.radius = size(truth.radius);
      }
      o.height = size(truth.height);
      o.mass = std::max(noise.min_mass, rng.gaussian(truth.mass, mass_sd));
      o.friction = std::max(noise.min_friction, rng.gaussian(truth.friction, friction_sd));
      o.pose = {rng.gaussian(truth.pose.x, position_sd), rng.gaussian(truth.pose.y, position_sd),
                rng.gaussian(truth.pose.yaw, yaw_sd)};
      placed = std::abs(o.pose.x) <= 0.5 * planning.table.size_x && std::abs(o.pose.y) <= 0.5 * planning.table.size_y;
      for (size_t j = 0; j < i && placed; ++j) placed = !footprintsOverlap(o, planning.objects[j]);
    }
    if (!placed) o = truth;
  }
  // An object kept as in the source scene (no draw fitted) can still overlap
  // a neighbour drawn larger before it. The source scene has no overlap, so
  // putting both of every overlapping pair back as in the source ends with
  // none (each pass puts at least one more back). Scenes without such a
  // pair, every one of the study's, are unchanged.
  for (bool again = true; again;)
  {
    again = false;
    for (size_t i = 0; i < planning.objects.size(); ++i)
      for (size_t j = i + 1; j < planning.objects.size(); ++j)
        if (footprintsOverlap(planning.objects[i], planning.objects[j]))
        {
          planning.objects[i] = execution_scene.objects[i];
          planning.objects[j] = execution_scene.objects[j];
          again = true;
        }
  }
  return planning;
}

}  // namespace gic

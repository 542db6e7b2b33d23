// Uncertainty levels (paper, "Simulation experiments", second and third
// footnotes): a planning world is the execution world with Gaussian noise on
// the objects' physical parameters, and the execution world adds Eq. (3)
// noise to the velocities at every physics step. Low is the footnotes'
// figures; medium and high multiply them by 2 and 3.
//
// The paper calls every noise figure a "variance". We read each as the
// STANDARD DEVIATION in the quantity's own unit (m, rad, kg, m/s, rad/s):
// as variances, a pose noise of 0.005 m^2 would be a 7 cm standard deviation
// (more than an object's width) and Eq. (3)'s 0.003 (m/s)^2 a 5.5 cm/s kick
// per physics step. The variance reading is a level of its own (var-...), so
// that a study can map both.
#pragma once

#include <cstdint>
#include <string>
#include <tuple>

#include "grasp_in_clutter/core/scene/scene.h"

namespace gic
{

// How the footnotes' figures are read (above).
enum class NoiseReading
{
  kStandardDeviation,
  kVariance
};

// A level: how many times the low level's figures the planning world's
// noise (`planning`) and Eq. (3)'s (`execution`) are. Named
//   none, low, medium, high       the paper's: 0, 1, 2, 3 times both;
//   x<M>                          M times both (x4: four times low);
//   p<M>e<N>                      M times the planning noise, N times Eq. (3)'s;
//   var-<any of the above>        the same, the figures read as variances:
//                                 standard deviation sqrt(M * figure).
struct Uncertainty
{
  std::string name = "none";
  double planning = 0.0;
  double execution = 0.0;
  NoiseReading reading = NoiseReading::kStandardDeviation;

  static Uncertainty none() { return {}; }
  static Uncertainty low() { return {"low", 1.0, 1.0}; }
  static Uncertainty medium() { return {"medium", 2.0, 2.0}; }
  static Uncertainty high() { return {"high", 3.0, 3.0}; }

  // The standard deviation of a quantity whose low-level figure is `figure`,
  // at `multiplier` times low (planning or execution).
  double deviation(double figure, double multiplier) const;
  // Eq. (3)'s beta [m/s, rad/s]: 0.003 at low.
  double executionVelocityNoise() const;
  // Less noise first (the studies' tables and figures).
  bool operator<(const Uncertainty& o) const
  {
    return std::tie(reading, planning, execution, name) < std::tie(o.reading, o.planning, o.execution, o.name);
  }
  bool operator==(const Uncertainty& o) const { return name == o.name; }
};

// Throws std::invalid_argument naming the level when `name` is none of the
// above, a multiplier is negative, not a number or above kMaxMultiplier, or
// Eq. (3)'s noise is above kMaxExecutionVelocityNoise.
Uncertainty parseUncertainty(const std::string& name);
constexpr double kMaxMultiplier = 100.0;
// Eq. (3)'s beta [m/s] a table can hold: up to x12's 0.036, objects left
// standing on the table for 30 s drift a few cm at most; from 0.039 on they
// slide off it with no robot near (docs/study.md, "Uncertainty levels";
// test Uncertainty.ObjectsStandStillUpToTheMostEq3Noise).
constexpr double kMaxExecutionVelocityNoise = 0.036;

// Standard deviations at the low level (second footnote).
struct PlanningNoise
{
  double position = 0.005;  // m, x and y
  double yaw = 0.005;       // rad
  double size = 0.005;      // m: box extents, cylinder radius, heights
  double mass = 0.01;       // kg
  double friction = 0.005;
  // Our guards, not the paper's: a perturbed size, mass or friction never
  // drops below these, and an object whose perturbed pose would overlap
  // another is re-drawn (all its parameters) up to `max_redraws` times, then
  // keeps its true parameters.
  double min_size = 0.005;
  double min_mass = 0.01;
  double min_friction = 0.05;
  int max_redraws = 100;
};

// The planning world's scene for an execution world's scene. No planning
// noise returns the scene unchanged. Deterministic in (scene, level, seed).
// Throws std::invalid_argument naming the level when its pose noise is more
// than the table can hold: three standard deviations of an object's position
// must be within half the table's shorter side, or most draws fall off it
// and the objects keep their true poses.
Scene makePlanningScene(const Scene& execution_scene, const Uncertainty& level, std::uint64_t seed,
                        const PlanningNoise& noise = {});

}  // namespace gic

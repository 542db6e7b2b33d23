#include "grasp_in_clutter/core/scene/random_scene.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "grasp_in_clutter/core/common/rng.h"

namespace gic
{

namespace
{

ObjectSpec randomObject(Rng& rng, const RandomSceneOptions& o, std::string name)
{
  ObjectSpec spec;
  spec.name = std::move(name);
  spec.shape = rng.uniform() < 0.5 ? Shape::kBox : Shape::kCylinder;
  if (spec.shape == Shape::kBox)
  {
    spec.extent_x = rng.uniform(o.box_extent_min, o.box_extent_max);
    spec.extent_y = rng.uniform(o.box_extent_min, o.box_extent_max);
    spec.height = rng.uniform(o.box_height_min, o.box_height_max);
  }
  else
  {
    spec.radius = rng.uniform(o.cylinder_radius_min, o.cylinder_radius_max);
    spec.height = rng.uniform(o.cylinder_height_min, o.cylinder_height_max);
  }
  spec.mass = rng.uniform(o.mass_min, o.mass_max);
  spec.friction = rng.uniform(o.friction_min, o.friction_max);
  return spec;
}

std::string formatTable(const TableSpec& t)
{
  char text[40];
  std::snprintf(text, sizeof text, "%.2f x %.2f m", t.size_x, t.size_y);
  return text;
}

// Conservative: the whole bounding circle must be on the table.
bool insideTable(const ObjectSpec& o, const TableSpec& t, double margin)
{
  const double r = o.boundingRadius() + margin;
  return std::abs(o.pose.x) <= 0.5 * t.size_x - r && std::abs(o.pose.y) <= 0.5 * t.size_y - r;
}

bool clearOfRobot(const ObjectSpec& o, const Scene& scene, double clearance)
{
  // The gripper starts outside the table; keep objects off the strip between
  // its fingertips and the table edge it faces (conservative: a disc).
  const double dx = o.pose.x - scene.robot.x, dy = o.pose.y - scene.robot.y;
  constexpr double kGripperReach = 0.10;  // palm centre to fingertips, models/robot.xml
  return std::hypot(dx, dy) > kGripperReach + o.boundingRadius() + clearance;
}

bool freeOf(const ObjectSpec& object, const Scene& scene, double clearance)
{
  for (const ObjectSpec& placed : scene.objects)
    if (footprintsOverlap(object, placed, clearance)) return false;
  return true;
}

// Half the width of an object's footprint across x.
double halfWidthAlongX(const ObjectSpec& o)
{
  if (o.shape == Shape::kCylinder) return o.radius;
  return 0.5 * (std::abs(o.extent_x * std::cos(o.pose.yaw)) + std::abs(o.extent_y * std::sin(o.pose.yaw)));
}

// The difficult scene's wall: rows across the robot's way to the target,
// each filled from one end with objects side by side, `clearance` apart, their
// yaw jittered a little so that the wall is not a grid. Returns the number placed.
int buildWall(Rng& rng, const RandomSceneOptions& o, Scene& scene)
{
  const double target_x = scene.objects.front().pose.x;
  int placed = 0;
  for (int row = 0; row < o.wall_rows && placed < o.other_objects; ++row)
  {
    const double y = o.wall_front_y + row * o.wall_row_pitch;
    double x = target_x - o.wall_half_width;
    // Until the row reaches past the wall's far end.
    while (placed < o.other_objects && x < target_x + o.wall_half_width)
    {
      ObjectSpec object = randomObject(rng, o, "object_" + std::to_string(placed + 1));
      object.pose = {0.0, y + rng.uniform(-0.005, 0.005), rng.uniform(-0.2, 0.2)};
      object.pose.x = x + o.clearance + halfWidthAlongX(object);
      // Slide it along the row until it is clear of its neighbour.
      while (!freeOf(object, scene, o.clearance)) object.pose.x += 0.001;
      if (!insideTable(object, scene.table, o.edge_margin)) break;
      scene.objects.push_back(object);
      ++placed;
      x = object.pose.x + halfWidthAlongX(object);
    }
  }
  return placed;
}

}  // namespace

Scene makeRandomScene(std::uint64_t seed, const RandomSceneOptions& options)
{
  if (options.other_objects < 0)
    throw std::invalid_argument("a random scene needs 0 or more other objects, not " +
                                std::to_string(options.other_objects));
  Rng rng(seed);
  Scene scene;
  constexpr int kMaxTries = 10000;

  ObjectSpec target = randomObject(rng, options, "target");
  for (int tries = 0;; ++tries)
  {
    if (tries == kMaxTries) throw std::runtime_error("cannot place the target");
    const double mean_y = options.difficult ? options.difficult_target_y : 0.0;
    target.pose = {rng.gaussian(0.0, options.target_position_stddev),
                   rng.gaussian(mean_y, options.target_position_stddev), rng.uniform(-M_PI, M_PI)};
    if (insideTable(target, scene.table, options.edge_margin)) break;
  }
  scene.objects.push_back(target);

  const int in_wall = options.difficult ? buildWall(rng, options, scene) : 0;
  for (int i = in_wall + 1; i <= options.other_objects; ++i)
  {
    ObjectSpec object = randomObject(rng, options, "object_" + std::to_string(i));
    for (int tries = 0;; ++tries)
    {
      if (tries == kMaxTries)
        throw std::runtime_error("random scene " + std::to_string(seed) + ": " + std::to_string(options.other_objects) +
                                 " other objects do not fit on the " + formatTable(scene.table) + " table: placed " +
                                 std::to_string(i - 1) + " besides the target, then no free spot for " + object.name +
                                 " in " + std::to_string(kMaxTries) + " tries; ask for fewer objects");
      const double half_x = 0.5 * scene.table.size_x, half_y = 0.5 * scene.table.size_y;
      object.pose = {rng.uniform(-half_x, half_x), rng.uniform(-half_y, half_y), rng.uniform(-M_PI, M_PI)};
      if (!insideTable(object, scene.table, options.edge_margin)) continue;
      if (!clearOfRobot(object, scene, options.robot_clearance)) continue;
      if (freeOf(object, scene, options.clearance)) break;
    }
    scene.objects.push_back(object);
  }
  return scene;
}

}  // namespace gic

#include "grasp_in_clutter/core/scene/scene.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

#include "grasp_in_clutter/core/common/errors.h"

namespace gic
{

const char* shapeName(Shape shape)
{
  return shape == Shape::kBox ? "box" : "cylinder";
}

double ObjectSpec::boundingRadius() const
{
  if (shape == Shape::kCylinder) return radius;
  return 0.5 * std::hypot(extent_x, extent_y);
}

int Scene::indexOf(const std::string& name) const
{
  for (size_t i = 0; i < objects.size(); ++i)
    if (objects[i].name == name) return static_cast<int>(i);
  return -1;
}

namespace
{

struct Vec2
{
  double x, y;
};

// Half-extent of a box's footprint projected on the unit axis (ax, ay).
double boxProjection(const ObjectSpec& box, double ax, double ay)
{
  const double c = std::cos(box.pose.yaw), s = std::sin(box.pose.yaw);
  const double hx = 0.5 * box.extent_x, hy = 0.5 * box.extent_y;
  return hx * std::abs(c * ax + s * ay) + hy * std::abs(-s * ax + c * ay);
}

bool boxBoxOverlap(const ObjectSpec& a, const ObjectSpec& b, double clearance)
{
  const Vec2 d{b.pose.x - a.pose.x, b.pose.y - a.pose.y};
  for (const ObjectSpec* box : {&a, &b})
  {
    const double c = std::cos(box->pose.yaw), s = std::sin(box->pose.yaw);
    for (const Vec2 axis : {Vec2{c, s}, Vec2{-s, c}})
    {
      const double separation = std::abs(d.x * axis.x + d.y * axis.y);
      if (separation >= boxProjection(a, axis.x, axis.y) + boxProjection(b, axis.x, axis.y) + clearance)
        return false;  // a separating axis
    }
  }
  return true;
}

bool boxCircleOverlap(const ObjectSpec& box, const ObjectSpec& cyl, double clearance)
{
  // The circle's centre in the box frame, then the nearest point of the box.
  const double c = std::cos(box.pose.yaw), s = std::sin(box.pose.yaw);
  const double dx = cyl.pose.x - box.pose.x, dy = cyl.pose.y - box.pose.y;
  const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
  const double hx = 0.5 * box.extent_x, hy = 0.5 * box.extent_y;
  const double nx = std::clamp(lx, -hx, hx), ny = std::clamp(ly, -hy, hy);
  return std::hypot(lx - nx, ly - ny) < cyl.radius + clearance;
}

void requirePositive(double value, const std::string& source, const std::string& field)
{
  if (!std::isfinite(value)) throw InputError(source, field, "is not a finite number");
  if (value <= 0.0) throw InputError(source, field, "must be positive, got " + std::to_string(value));
}

void requireFinite(double value, const std::string& source, const std::string& field)
{
  if (!std::isfinite(value)) throw InputError(source, field, "is not a finite number");
}

}  // namespace

bool footprintsOverlap(const ObjectSpec& a, const ObjectSpec& b, double clearance)
{
  const double centre_distance = std::hypot(a.pose.x - b.pose.x, a.pose.y - b.pose.y);
  if (centre_distance >= a.boundingRadius() + b.boundingRadius() + clearance) return false;
  if (a.shape == Shape::kCylinder && b.shape == Shape::kCylinder)
    return centre_distance < a.radius + b.radius + clearance;
  if (a.shape == Shape::kBox && b.shape == Shape::kBox) return boxBoxOverlap(a, b, clearance);
  return a.shape == Shape::kBox ? boxCircleOverlap(a, b, clearance) : boxCircleOverlap(b, a, clearance);
}

namespace
{
// More objects than the table holds: said before the first overlap they make.
void requireObjectsFit(const Scene& scene, const std::string& source)
{
  double footprints = 0.0;
  for (const ObjectSpec& o : scene.objects)
    footprints += o.shape == Shape::kBox ? o.extent_x * o.extent_y : M_PI * o.radius * o.radius;
  const double table = scene.table.size_x * scene.table.size_y;
  if (footprints > table)
    throw InputError(source, "objects",
                     std::to_string(scene.objects.size()) + " objects do not fit on the table: their footprints cover " +
                         std::to_string(footprints) + " m^2, the table " + std::to_string(table) + " m^2");
}
}  // namespace

void validateScene(const Scene& scene, const std::string& source)
{
  requirePositive(scene.table.size_x, source, "table.size_x");
  requirePositive(scene.table.size_y, source, "table.size_y");
  requireFinite(scene.robot.x, source, "robot.x");
  requireFinite(scene.robot.y, source, "robot.y");
  requireFinite(scene.robot.rotation, source, "robot.rotation");
  requireFinite(scene.robot.gripper, source, "robot.gripper");
  if (scene.robot.gripper < 0.0) throw InputError(source, "robot.gripper", "opening must not be negative");
  if (scene.objects.empty()) throw InputError(source, "objects", "the scene has no objects");

  std::set<std::string> names;
  for (size_t i = 0; i < scene.objects.size(); ++i)
  {
    const ObjectSpec& o = scene.objects[i];
    const std::string at = "objects[" + std::to_string(i) + "]";
    if (o.name.empty()) throw InputError(source, at + ".name", "is empty");
    // Names become tf frames and topic names: keep them to ROS-safe characters.
    for (const char c : o.name)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
        throw InputError(source, at + ".name", "'" + o.name + "' may contain only letters, digits and '_'");
    if (!names.insert(o.name).second) throw InputError(source, at + ".name", "'" + o.name + "' is used twice");
    const std::string field = at + " (" + o.name + ")";
    if (o.shape == Shape::kBox)
    {
      requirePositive(o.extent_x, source, field + ".extent_x");
      requirePositive(o.extent_y, source, field + ".extent_y");
    }
    else
    {
      requirePositive(o.radius, source, field + ".radius");
    }
    requirePositive(o.height, source, field + ".height");
    requirePositive(o.mass, source, field + ".mass");
    requirePositive(o.friction, source, field + ".friction");
    requireFinite(o.pose.x, source, field + ".pose.x");
    requireFinite(o.pose.y, source, field + ".pose.y");
    requireFinite(o.pose.yaw, source, field + ".pose.yaw");
    if (std::abs(o.pose.x) > 0.5 * scene.table.size_x || std::abs(o.pose.y) > 0.5 * scene.table.size_y)
      throw InputError(source, field + ".pose", "the object's centre is off the table");
  }
  requireObjectsFit(scene, source);
  for (size_t i = 0; i < scene.objects.size(); ++i)
    for (size_t j = i + 1; j < scene.objects.size(); ++j)
      if (footprintsOverlap(scene.objects[i], scene.objects[j]))
        throw InputError(source, "objects",
                         "'" + scene.objects[i].name + "' and '" + scene.objects[j].name + "' overlap");
}

}  // namespace gic

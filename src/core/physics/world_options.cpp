#include "grasp_in_clutter/core/physics/world_options.h"

#include <cstdlib>

#include "grasp_in_clutter/core/common/errors.h"
#include "grasp_in_clutter/core/common/yaml_fields.h"

namespace gic
{

namespace
{

void requireRange(const YamlFields& f, const std::string& key, double value, double lo, double hi)
{
  if (value < lo || value > hi)
    throw InputError(f.source(), f.fieldPath(key),
                     "must be between " + std::to_string(lo) + " and " + std::to_string(hi));
}

}  // namespace

WorldOptions loadWorldOptions(const std::string& path)
{
  const YamlFields doc(loadYamlFile(path), path, "");
  WorldOptions options;

  const YamlFields physics = doc.map("physics");
  PhysicsOptions& p = options.physics;
  p.timestep = physics.number("timestep");
  requireRange(physics, "timestep", p.timestep, 1e-4, 0.02);
  p.solver_iterations = physics.integer("solver_iterations");
  requireRange(physics, "solver_iterations", p.solver_iterations, 1, 1000);
  p.solver_tolerance = physics.number("solver_tolerance");
  requireRange(physics, "solver_tolerance", p.solver_tolerance, 0.0, 1.0);
  p.multiccd = physics.flag("multiccd", p.multiccd);
  p.contact_timeconst = physics.number("contact_timeconst");
  if (p.contact_timeconst < 2.0 * p.timestep)
    throw InputError(path, "physics.contact_timeconst", "must be at least twice physics.timestep");
  p.table_friction = physics.number("table_friction");
  requireRange(physics, "table_friction", p.table_friction, 0.0, 10.0);
  p.max_object_speed = physics.number("max_object_speed", p.max_object_speed);
  requireRange(physics, "max_object_speed", p.max_object_speed, 0.0, 1000.0);
  p.servo_force_limit = physics.number("servo_force_limit", p.servo_force_limit);
  requireRange(physics, "servo_force_limit", p.servo_force_limit, 0.0, 1e6);
  p.servo_torque_limit = physics.number("servo_torque_limit", p.servo_torque_limit);
  requireRange(physics, "servo_torque_limit", p.servo_torque_limit, 0.0, 1e6);
  p.contacts_per_object = physics.integer("contacts_per_object", p.contacts_per_object);
  requireRange(physics, "contacts_per_object", p.contacts_per_object, 1, 1000);
  physics.rejectUnknownKeys();

  const YamlFields regions = doc.map("regions");
  TaskRegionOptions& r = options.regions;
  r.pregrasp_half_length = regions.number("pregrasp_half_length");
  requireRange(regions, "pregrasp_half_length", r.pregrasp_half_length, 0.001, 0.2);
  r.pregrasp_half_width = regions.number("pregrasp_half_width");
  requireRange(regions, "pregrasp_half_width", r.pregrasp_half_width, 0.001, 0.2);
  r.pregrasp_max_tilt = regions.number("pregrasp_max_tilt");
  requireRange(regions, "pregrasp_max_tilt", r.pregrasp_max_tilt, 0.0, 3.15);
  r.off_table_drop = regions.number("off_table_drop");
  requireRange(regions, "off_table_drop", r.off_table_drop, 0.0, 1.0);
  r.topple_tilt = regions.number("topple_tilt");
  requireRange(regions, "topple_tilt", r.topple_tilt, 0.0, 3.15);
  regions.rejectUnknownKeys();

  doc.rejectUnknownKeys();
  return options;
}

std::string defaultModelsDir()
{
  if (const char* dir = std::getenv("GIC_MODELS_DIR")) return dir;
  return GIC_SOURCE_DIR "/models";
}

std::string defaultConfigDir()
{
  if (const char* dir = std::getenv("GIC_CONFIG_DIR")) return dir;
  return GIC_SOURCE_DIR "/config";
}

}  // namespace gic

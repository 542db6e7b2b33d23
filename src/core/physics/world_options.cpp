#include "grasp_in_clutter/core/physics/world_options.h"

#include <cstdlib>
#include <optional>
#include <type_traits>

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

WorldOptions loadWorldOptions(const std::string& path, const WorldOptions* base)
{
  const YamlFields doc(loadYamlFile(path), path, "");
  WorldOptions options = base ? *base : WorldOptions{};
  // Over a base every key is optional and keeps the base's value; alone,
  // the file must give every key without a default.
  const auto section = [&](const char* name) -> std::optional<YamlFields>
  {
    if (base && !doc.has(name)) return std::nullopt;
    return doc.map(name);
  };
  // A number or a whole number, by the value's type, checked to [lo, hi].
  const auto read = [&](const YamlFields& f, const char* key, auto& value, bool required, double lo, double hi)
  {
    const bool optional = base || !required;
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, int>)
      value = optional ? f.integer(key, value) : f.integer(key);
    else
      value = optional ? f.number(key, value) : f.number(key);
    requireRange(f, key, value, lo, hi);
  };

  if (const auto physics = section("physics"))
  {
    PhysicsOptions& p = options.physics;
    read(*physics, "timestep", p.timestep, true, 1e-4, 0.02);
    read(*physics, "solver_iterations", p.solver_iterations, true, 1, 1000);
    read(*physics, "solver_tolerance", p.solver_tolerance, true, 0.0, 1.0);
    p.multiccd = physics->flag("multiccd", p.multiccd);
    read(*physics, "contact_timeconst", p.contact_timeconst, true, 0.0, 10.0);
    if (p.contact_timeconst < 2.0 * p.timestep)
      throw InputError(path, "physics.contact_timeconst", "must be at least twice physics.timestep");
    read(*physics, "table_friction", p.table_friction, true, 0.0, 10.0);
    read(*physics, "max_object_speed", p.max_object_speed, false, 0.0, 1000.0);
    read(*physics, "servo_force_limit", p.servo_force_limit, false, 0.0, 1e6);
    read(*physics, "servo_torque_limit", p.servo_torque_limit, false, 0.0, 1e6);
    read(*physics, "contacts_per_object", p.contacts_per_object, false, 1, 1000);
    physics->rejectUnknownKeys();
  }

  if (const auto regions = section("regions"))
  {
    TaskRegionOptions& r = options.regions;
    read(*regions, "pregrasp_half_length", r.pregrasp_half_length, true, 0.001, 0.2);
    read(*regions, "pregrasp_half_width", r.pregrasp_half_width, true, 0.001, 0.2);
    read(*regions, "pregrasp_max_tilt", r.pregrasp_max_tilt, true, 0.0, 3.15);
    read(*regions, "off_table_drop", r.off_table_drop, true, 0.0, 1.0);
    read(*regions, "topple_tilt", r.topple_tilt, true, 0.0, 3.15);
    regions->rejectUnknownKeys();
  }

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

#include "grasp_in_clutter/core/base/robot_config.h"

#include <algorithm>

#include "grasp_in_clutter/core/common/errors.h"
#include "grasp_in_clutter/core/common/yaml_fields.h"

namespace gic
{

namespace
{

double positive(const YamlFields& f, const std::string& key)
{
  const double value = f.number(key);
  if (!(value > 0.0)) throw InputError(f.source(), f.fieldPath(key), "must be positive");
  return value;
}

}  // namespace

BaseConfig loadBaseConfig(const std::string& path)
{
  const YamlFields doc(loadYamlFile(path), path, "");
  BaseConfig c;
  const YamlFields mount = doc.map("gripper_in_base");
  c.mount = {mount.number("x"), mount.number("y"), mount.number("yaw")};
  mount.rejectUnknownKeys();
  const YamlFields limits = doc.map("limits");
  c.limits.max_linear = positive(limits, "max_linear");
  c.limits.max_linear_accel = positive(limits, "max_linear_accel");
  c.limits.max_angular = positive(limits, "max_angular");
  c.limits.max_angular_accel = positive(limits, "max_angular_accel");
  limits.rejectUnknownKeys();
  if (doc.has("task_limits"))
  {
    const YamlFields caps = doc.map("task_limits");
    c.limits.max_linear = std::min(c.limits.max_linear, positive(caps, "max_linear"));
    c.limits.max_angular = std::min(c.limits.max_angular, positive(caps, "max_angular"));
    caps.rejectUnknownKeys();
  }
  return c;
}

}  // namespace gic

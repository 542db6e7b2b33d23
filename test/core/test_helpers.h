// Small helpers shared by the core tests.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <sstream>
#include <string>

#include "grasp_in_clutter/core/common/errors.h"
#include "grasp_in_clutter/core/physics/world_options.h"
#include "grasp_in_clutter/core/planning/pbsto.h"
#include "grasp_in_clutter/core/scene/scene.h"

namespace gic::test
{

inline WorldOptions worldOptions()
{
  return loadWorldOptions(std::string(GIC_SOURCE_DIR) + "/config/world.yaml");
}

// The planner as shipped (the options' defaults) and as the paper has it
// (config/planner_paper.yaml), on `threads` threads.
inline PlannerOptions shippedOptions(int threads = 2)
{
  PlannerOptions o;
  o.pbsto.threads = threads;
  return o;
}
inline PlannerOptions paperOptions(int threads = 2)
{
  PlannerOptions o = loadPlannerOptions(std::string(GIC_SOURCE_DIR) + "/config/planner_paper.yaml");
  o.pbsto.threads = threads;
  return o;
}

// Every setting, one "section.key: value" line each, exactly (for comparing
// option sets).
inline std::string optionsText(const PlannerOptions& o)
{
  std::string text;
  for (const PlannerSetting& s : plannerSettings()) text += s.key() + ": " + settingText(s, o) + "\n";
  return text;
}

// One object on an otherwise empty table, for hand-built situations.
inline ObjectSpec box(const std::string& name, double x, double y, double yaw = 0.0, double extent = 0.04)
{
  ObjectSpec o;
  o.name = name;
  o.shape = Shape::kBox;
  o.extent_x = o.extent_y = extent;
  o.height = 0.04;
  o.mass = 0.5;
  o.friction = 0.4;
  o.pose = {x, y, yaw};
  return o;
}

inline ObjectSpec cylinder(const std::string& name, double x, double y, double radius = 0.035)
{
  ObjectSpec o;
  o.name = name;
  o.shape = Shape::kCylinder;
  o.radius = radius;
  o.height = 0.05;
  o.mass = 0.5;
  o.friction = 0.4;
  o.pose = {x, y, 0.0};
  return o;
}

// A 3 cm box between the fingers before a 4 cm target box (3 to 6 cm
// along them; the target 7 to 11), the gripper facing +y: the state the
// back-off from clutter before the target is for.
inline Scene boxBeforeTheTarget()
{
  Scene scene;
  scene.robot = {0.0, -0.09, M_PI / 2, 0.12};
  scene.objects = {box("target", 0.0, 0.0), box("object_1", 0.0, -0.045, 0.0, 0.03)};
  return scene;
}

// The same controls and cost, bit for bit.
inline void expectSamePlan(const PbstoResult& a, const PbstoResult& b)
{
  ASSERT_EQ(a.plan.controls.size(), b.plan.controls.size());
  for (size_t t = 0; t < a.plan.controls.size(); ++t) EXPECT_EQ(a.plan.controls[t], b.plan.controls[t]) << t;
  EXPECT_EQ(a.plan.cost, b.plan.cost);
}

// Expects `body` to throw InputError whose message contains every fragment.
inline void expectInputError(const std::function<void()>& body, std::initializer_list<std::string> fragments)
{
  try
  {
    body();
    ADD_FAILURE() << "no InputError thrown";
  }
  catch (const InputError& e)
  {
    for (const std::string& fragment : fragments)
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
          << "'" << e.what() << "' does not mention '" << fragment << "'";
  }
}

}  // namespace gic::test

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
  std::ostringstream out;
  out.precision(17);
  const auto list = [](const auto& values)
  {
    std::ostringstream text;
    text.precision(17);
    for (double v : values) text << v << " ";
    return text.str();
  };
  const CostWeights& c = o.cost;
  out << "cost.w_g: " << c.w_g << "\ncost.w_phi: " << c.w_phi << "\ncost.w_e: " << c.w_e << "\ncost.k: " << c.k
      << "\ncost.w_a: " << c.w_a << "\ncost.w_d: " << c.w_d << "\ncost.safe_zone_margin: " << c.safe_zone_margin
      << "\ncost.w_clear: " << c.w_clear << "\ncost.w_target: " << c.w_target << "\n";
  const ApproachOptions& a = o.approach;
  out << "approach.angles: " << list(a.angles) << "\napproach.via_distance: " << a.via_distance
      << "\napproach.avoid_failed: " << a.avoid_failed << "\napproach.prefer_clear: " << a.prefer_clear << "\n";
  const FeasibilityOptions& f = o.feasibility;
  out << "feasibility.reject_unsafe: " << f.reject_unsafe << "\nfeasibility.backoff_distance: " << f.backoff_distance
      << "\nfeasibility.backoff_iterations: " << f.backoff_iterations
      << "\nfeasibility.backoff_follow_speed: " << f.backoff_follow_speed
      << "\nfeasibility.backoff_plan_overrun_max: " << f.backoff_plan_overrun_max
      << "\nfeasibility.backoff_clear_distance: " << f.backoff_clear_distance
      << "\nfeasibility.stuck_replans: " << f.stuck_replans << "\nfeasibility.stuck_progress: " << f.stuck_progress
      << "\nfeasibility.clear_before_target: " << f.clear_before_target
      << "\nfeasibility.clear_reach: " << f.clear_reach << "\n";
  const PbstoOptions& p = o.pbsto;
  out << "pbsto.samples: " << p.samples << "\npbsto.update: " << static_cast<int>(p.update)
      << "\npbsto.weight_sharpness: " << p.weight_sharpness << "\npbsto.sampling_stddev: " << p.sampling_stddev
      << "\npbsto.noise_scale: " << list(p.noise_scale) << "\npbsto.cost_threshold: " << p.cost_threshold
      << "\npbsto.min_steps: " << p.min_steps << "\npbsto.control_duration: " << p.control_duration
      << "\npbsto.threads: " << p.threads << "\npbsto.freeze_margin: " << p.freeze_margin << "\n";
  const ReplanOptions& r = o.replan;
  out << "replan.many_iterations: " << r.many_iterations << "\nreplan.few_iterations: " << r.few_iterations
      << "\nreplan.fresh_line: " << r.fresh_line << "\nreplan.fresh_line_avoids_failed: " << r.fresh_line_avoids_failed
      << "\nreplan.state_deviation_threshold: " << r.state_deviation_threshold
      << "\nreplan.initial_actions: " << r.initial_actions << "\nreplan.initial_speed: " << r.initial_speed
      << "\nreplan.time_limit: " << r.time_limit << "\nreplan.close_duration: " << r.close_duration
      << "\nreplan.close_rate: " << r.close_rate << "\nreplan.grasp_attempts: " << r.grasp_attempts
      << "\nreplan.charge_per_rollout_action: " << r.charge_per_rollout_action << "\nreplan.overlap: " << r.overlap
      << "\nreplan.overlap_lead: " << r.overlap_lead << "\nreplan.overlap_lead_factor: " << r.overlap_lead_factor
      << "\nreplan.overlap_lead_max: " << r.overlap_lead_max
      << "\nreplan.overlap_velocity_window: " << r.overlap_velocity_window << "\n";
  return out.str();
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

// The controls stay within what the base executes over many re-plans that
// miss the goal (Pbsto's base, withinBaseSpeed). Behind the wall of
// difficult scene 80000 (docs/notebook/or_optimiser.md traces it) no
// six-action plan reaches the goal; each one-iteration re-plan keeps some
// sample's noise and the next perturbs it again. A command the base would
// slow is predicted as slowed, so its excess costs nothing and would walk
// on unseen; held at what the base executes, it cannot.
#include <gtest/gtest.h>

#include <algorithm>

#include "grasp_in_clutter/core/base/robot_config.h"
#include "grasp_in_clutter/core/planning/pbsto.h"
#include "grasp_in_clutter/core/planning/straight_line.h"
#include "grasp_in_clutter/core/scene/random_scene.h"
#include "test_helpers.h"

namespace gic
{
namespace
{

constexpr std::uint64_t kWallScene = 80000;
constexpr int kReplans = 50;

BaseConfig shippedBase()
{
  return loadBaseConfig(std::string(GIC_SOURCE_DIR) + "/config/robot.yaml");
}

struct Walk
{
  double fastest_base = 0.0;  // the base's highest speed any planned control asks for [m/s]
  double fastest_turn = 0.0;  // and its highest turn rate [rad/s]
  int reached = 0;            // re-plans whose plan reached the goal
};

// OR's line-12 re-plans (FewIter = 1, the warm start beside a fresh straight
// line) from x_0, kReplans times, each warm-started from the last.
Walk replanBehindTheWall(const std::optional<BaseConfig>& base)
{
  RandomSceneOptions scene_options;
  scene_options.difficult = true;
  const auto model = WorldModel::build(makeRandomScene(kWallScene, scene_options), test::worldOptions());
  const PlannerOptions o = test::shippedOptions(2);
  const WorldState x0 = model->initialState();
  Pbsto planner(model, o, model->targetIndex(), base);
  const std::vector<Control> line = straightLineControls(*model, x0, model->targetIndex(), o.replan.initial_actions,
                                                         o.replan.initial_speed, o.pbsto.control_duration);
  const BaseConfig mount = shippedBase();
  std::vector<Control> warm = line;
  Walk walk;
  for (int r = 0; r < kReplans; ++r)
  {
    const PbstoResult result = planner.optimize(x0, warm, o.replan.few_iterations, 1000 + r, {line});
    if (planner.reachesGoal(result.plan)) ++walk.reached;
    warm = result.plan.controls;
    for (size_t t = 0; t < warm.size(); ++t)
    {
      const double theta = result.plan.states[t].robot[kRobotRotation] - mount.mount.yaw;
      const BaseTwist twist = gripperToBaseTwist(warm[t].head<3>(), theta, mount.mount);
      walk.fastest_base = std::max(walk.fastest_base, std::hypot(twist.vx, twist.vy));
      walk.fastest_turn = std::max(walk.fastest_turn, std::abs(twist.wz));
    }
    while (warm.size() < line.size()) warm.push_back(line[warm.size()]);
  }
  return walk;
}

TEST(ControlWalk, ControlsStayWithinTheBasesCapsOverFiftyReplansThatMissTheGoal)
{
  const BaseConfig base = shippedBase();
  const Walk walk = replanBehindTheWall(base);
  EXPECT_EQ(walk.reached, 0) << "the premise: no re-plan reaches the goal from behind the wall";
  EXPECT_LE(walk.fastest_base, base.limits.max_linear + 1e-9);
  EXPECT_LE(walk.fastest_turn, base.limits.max_angular + 1e-9);
}

// Without the base the same re-plans ask for more than it executes.
TEST(ControlWalk, WithoutTheBaseTheControlsLeaveItsCaps)
{
  const BaseConfig base = shippedBase();
  const Walk walk = replanBehindTheWall(std::nullopt);
  EXPECT_EQ(walk.reached, 0);
  EXPECT_TRUE(walk.fastest_base > base.limits.max_linear || walk.fastest_turn > base.limits.max_angular)
      << walk.fastest_base << " m/s, " << walk.fastest_turn << " rad/s";
}

}  // namespace
}  // namespace gic

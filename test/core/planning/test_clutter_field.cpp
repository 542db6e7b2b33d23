#include <gtest/gtest.h>

#include "grasp_in_clutter/core/planning/clutter_field.h"
#include "grasp_in_clutter/core/planning/cost.h"
#include "test_helpers.h"

namespace gic
{
namespace
{

// The target at the back of the table behind a wall of cylinders from
// x = -0.16 to 0.16 (the difficult scenes' shape, made small).
Scene wallBeforeTheTarget()
{
  Scene s;
  s.objects = {test::cylinder("target", 0.0, 0.15)};
  for (int i = 0; i < 5; ++i)
    s.objects.push_back(test::cylinder("wall_" + std::to_string(i), -0.16 + 0.08 * i, 0.0, 0.035));
  return s;
}

TEST(ClutterField, IsZeroWithNothingButTheTarget)
{
  Scene s;
  s.objects = {test::cylinder("target", 0.05, 0.1)};
  const auto model = WorldModel::build(s, test::worldOptions());
  ClutterField field;
  field.build(*model, model->initialState(), 0, 3.0);
  for (double x = -0.3; x <= 0.3; x += 0.05)
    for (double y = -0.3; y <= 0.3; y += 0.05) EXPECT_NEAR(field.detour({x, y}), 0.0, 1e-12) << x << ", " << y;
}

TEST(ClutterField, GrowsBehindAWallAndNotBesideTheTarget)
{
  const auto model = WorldModel::build(wallBeforeTheTarget(), test::worldOptions());
  ClutterField field;
  field.build(*model, model->initialState(), 0, 3.0);
  // Straight behind the wall the way round it is some 0.2 m longer.
  EXPECT_GT(field.detour({0.0, -0.15}), 0.1);
  // Beside the target, with nothing between, no detour.
  EXPECT_NEAR(field.detour({0.0, 0.25}), 0.0, 1e-9);
  EXPECT_NEAR(field.detour({0.15, 0.15}), 0.0, 1e-9);
  // Beyond the grid, its border's value: no way round outside it.
  EXPECT_DOUBLE_EQ(field.detour({0.0, -2.0}), field.detour({0.0, -0.5}));
}

// c_g's distance lengthened by the detour: a state behind the wall costs
// more than one as far from the target in the open, and the cost is the
// paper's where there is no clutter in the way.
TEST(ClutterField, PlanningTerminalChargesTheDetour)
{
  const auto model = WorldModel::build(wallBeforeTheTarget(), test::worldOptions());
  CostWeights w;
  w.w_clear = 0.0;
  CostModel cost(*model, w, 0);
  const WorldState x0 = model->initialState();
  const double reach = model->gripper().grasp_point;
  WorldState behind = x0, beside = x0;
  behind.robot << 0.0, -0.15 - reach, M_PI / 2, 0.12;  // the grasp point 0.3 m before the target, the wall between
  beside.robot << 0.3 + reach, 0.15, M_PI, 0.12;       // 0.3 m to its side, facing it, nothing between
  EXPECT_NEAR(cost.terminal(behind), cost.terminal(beside), 1e-6);

  EXPECT_EQ(cost.planningTerminal(behind), cost.terminal(behind));  // no field observed yet
  CostWeights paper = w;
  paper.w_detour = 0.0;  // the paper's c_g: no field
  CostModel straight(*model, paper, 0);
  straight.observeClutter(x0);
  EXPECT_EQ(straight.planningTerminal(behind), straight.terminal(behind));
  cost.observeClutter(x0);
  EXPECT_NEAR(cost.planningTerminal(beside), cost.terminal(beside), 1e-6);
  EXPECT_GT(cost.planningTerminal(behind), cost.terminal(behind) + w.w_g * 0.1 * 0.1);
}

}  // namespace
}  // namespace gic

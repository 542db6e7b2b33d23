// The back-off (back_off.h): straight back along the heading, and shortened
// where the planning world predicts it would push an object off the table.
#include <gtest/gtest.h>

#include "grasp_in_clutter/core/planning/back_off.h"
#include "test_helpers.h"

namespace gic
{
namespace
{

// The gripper faces -y at y = 0.22 on the 0.6 m table; a 3.5 cm cylinder
// stands 1.5 cm behind its 1 cm palm, its centre 2 cm from the edge (y = 0.3).
// The target is far ahead.
Scene cylinderBehindThePalm()
{
  Scene scene;
  scene.robot = {0.0, 0.22, -M_PI / 2, 0.12};
  scene.objects = {test::cylinder("target", 0.0, -0.15), test::cylinder("behind", 0.0, 0.28)};
  return scene;
}

double distanceOf(const Control& u, const PlannerOptions& o)
{
  return u.head<2>().norm() * o.pbsto.control_duration;
}

// The usual 5 cm back-off would push the cylinder 3.5 cm, off the table
// (checked below in the planning world itself); a half of it pushes it less
// than 1 cm and is the one taken.
TEST(BackOff, IsShortenedWhereItWouldPushAnObjectOffTheTable)
{
  const auto model = WorldModel::build(cylinderBehindThePalm(), test::worldOptions());
  const PlannerOptions o = test::shippedOptions(1);
  Pbsto planner(model, o, model->targetIndex());
  ActionPredictor predictor(model, o.pbsto.freeze_margin);
  const WorldState x = model->initialState();
  const Control usual = backAlongHeading(x, o.feasibility.backoff_distance / o.pbsto.control_duration);
  ASSERT_TRUE(planner.task().forbids(predictor.predict(x, usual, o.pbsto.control_duration)))
      << "the scene does not test the check: the usual back-off keeps the cylinder on the table";

  const Control back = backOffControl(planner, predictor, x);
  EXPECT_NEAR(distanceOf(back, o), 0.5 * o.feasibility.backoff_distance, 1e-9);
  EXPECT_GT(back[kRobotY], 0.0);  // still straight back, along +y
  EXPECT_NEAR(back[kRobotX], 0.0, 1e-9);
  const WorldState end = predictor.predict(x, back, o.pbsto.control_duration);
  EXPECT_FALSE(planner.task().forbids(end));
  EXPECT_LT((end.objects[1].position - x.objects[1].position).norm(), 0.01);
}

// A back-off that leaves the object on the table but pushes it 2.5 cm
// toward the edge, outside the safe zone, is shortened too.
TEST(BackOff, IsShortenedWhereItWouldPushAnObjectToTheEdge)
{
  Scene scene = cylinderBehindThePalm();
  scene.robot.y = 0.19;  // 2.5 cm between the palm and the cylinder
  scene.objects[1].pose.y = 0.26;
  const auto model = WorldModel::build(scene, test::worldOptions());
  const PlannerOptions o = test::shippedOptions(1);
  Pbsto planner(model, o, model->targetIndex());
  ActionPredictor predictor(model, o.pbsto.freeze_margin);
  const WorldState x = model->initialState();
  const Control usual = backAlongHeading(x, o.feasibility.backoff_distance / o.pbsto.control_duration);
  const WorldState pushed = predictor.predict(x, usual, o.pbsto.control_duration);
  ASSERT_FALSE(planner.task().forbids(pushed));
  ASSERT_GT((pushed.objects[1].position - x.objects[1].position).norm(), 0.015);
  ASSERT_FALSE(planner.cost().inSafeZone(pushed.objects[1].position));
  EXPECT_NEAR(distanceOf(backOffControl(planner, predictor, x), o), 0.5 * o.feasibility.backoff_distance, 1e-9);
}

// Nothing behind the palm: the back-off is the usual one.
TEST(BackOff, NothingBehindThePalmBacksOffTheUsualDistance)
{
  Scene scene = cylinderBehindThePalm();
  scene.objects.pop_back();
  const auto model = WorldModel::build(scene, test::worldOptions());
  const PlannerOptions o = test::shippedOptions(1);
  Pbsto planner(model, o, model->targetIndex());
  ActionPredictor predictor(model, o.pbsto.freeze_margin);
  EXPECT_NEAR(distanceOf(backOffControl(planner, predictor, model->initialState()), o), o.feasibility.backoff_distance, 1e-9);
}

}  // namespace
}  // namespace gic

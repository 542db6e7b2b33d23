// The planning world learns its objects' sizes from what the actions did
// (size_growth.h): a box the planning world has far too small is pushed by
// the palm further than the planning world predicts, and grows, along the
// push.
#include <gtest/gtest.h>

#include <algorithm>

#include "grasp_in_clutter/core/physics/world.h"
#include "grasp_in_clutter/core/planning/replanning.h"
#include "grasp_in_clutter/core/planning/size_growth.h"
#include "grasp_in_clutter/core/study/sim_execution_world.h"
#include "test_helpers.h"

namespace gic
{
namespace
{

constexpr double kTrueSide = 0.04;
constexpr double kMaxGrowth = 0.02;
const Control kForward(0.0, 0.1, 0.0, 0.0);  // the palm 10 cm on toward +y in one action

// The target far off; object_1 between the open fingers, its near face 4 cm
// before the palm's: the palm reaches it after 4 cm and pushes it on.
Scene pushedBox(double side)
{
  Scene s;
  s.objects = {test::cylinder("target", 0.2, 0.2), test::box("object_1", 0.0, -0.22, 0.0, side)};
  return s;
}

struct Pushed
{
  WorldState before, after;
};

// The action in the true world, observed before and after.
Pushed pushInTheTrueWorld(const Scene& truth)
{
  World world(WorldModel::build(truth, test::worldOptions()));
  Pushed p;
  p.before = world.state();
  EXPECT_TRUE(world.stepPhysics(kForward, world.worldModel().stepsFor(1.0)).ok);
  p.after = world.state();
  return p;
}

SizeGrowth growthOn(const Scene& planning)
{
  return SizeGrowth(WorldModel::build(planning, test::worldOptions()), 0.0, std::nullopt, kMaxGrowth);
}

TEST(SizeGrowth, ABoxPushedFurtherThanPredictedGrowsTowardItsSize)
{
  const Pushed p = pushInTheTrueWorld(pushedBox(kTrueSide));
  const double pushed = p.after.objects[1].position.y() - p.before.objects[1].position.y();
  ASSERT_GT(pushed, 0.04) << "the premise: the palm pushes the true box";
  SizeGrowth growth = growthOn(pushedBox(0.01));
  const auto grown = growth.observe(p.before, kForward, 1.0, p.after).model;
  ASSERT_TRUE(grown) << "the box moved centimetres more than the 1 cm box of the planning world would";
  const ObjectSpec& box = grown->scene().objects[1];
  EXPECT_GT(box.extent_y, 0.01 + 0.005) << "the side the push is along";
  EXPECT_LE(box.extent_x + box.extent_y, 0.02 + kMaxGrowth + 1e-12) << "at most replan.size_growth an action";
  EXPECT_LT(box.extent_x - 0.01, 0.25 * (box.extent_y - 0.01)) << "the side across the push grows far less";
  EXPECT_EQ(grown->scene().objects[0].radius, pushedBox(0.01).objects[0].radius) << "the target did not move";
  EXPECT_EQ(&growth.model(), grown.get()) << "the next action is replayed in the grown world";
}

TEST(SizeGrowth, AWorldThatPredictsThePushKeepsItsSizes)
{
  const Pushed p = pushInTheTrueWorld(pushedBox(kTrueSide));
  SizeGrowth growth = growthOn(pushedBox(kTrueSide));
  EXPECT_FALSE(growth.observe(p.before, kForward, 1.0, p.after).model);
}

// A chain: the palm pushes object_1 into object_2, 2 cm ahead of it.
Scene chainOfBoxes(double first_side, double second_side)
{
  Scene s = pushedBox(first_side);
  s.objects.push_back(test::box("object_2", 0.0, -0.22 + 0.5 * kTrueSide + 0.02 + 0.5 * kTrueSide, 0.0, second_side));
  return s;
}

// The planning world has object_1 2 cm short and object_2 right. It
// predicts object_1 pushed 1 cm less far (its near face is 1 cm off), and
// object_2, pushed on by it, 2 cm less far (both its faces): object_2 is
// the more surprised, though its own size is right. Grown, object_1
// explains object_2's motion.
TEST(SizeGrowth, AChainIsExplainedFromTheGripperOutward)
{
  const Pushed p = pushInTheTrueWorld(chainOfBoxes(kTrueSide, kTrueSide));
  const double pushed_on = p.after.objects[2].position.y() - p.before.objects[2].position.y();
  ASSERT_GT(pushed_on, 0.02) << "the premise: object_1 pushes object_2 on";
  const Scene planning = chainOfBoxes(kTrueSide - 0.02, kTrueSide);
  {
    World replay(WorldModel::build(planning, test::worldOptions()));
    replay.setState(p.before);
    ASSERT_TRUE(replay.stepPhysics(kForward, replay.worldModel().stepsFor(1.0)).ok);
    ASSERT_GT(pushed_on - (replay.state().objects[2].position.y() - p.before.objects[2].position.y()),
              SizeGrowth::kSurprise)
        << "the premise: in the planning world object_2 is surprised too";
  }
  SizeGrowth growth = growthOn(planning);
  const SizeGrowth::Update update = growth.observe(p.before, kForward, 1.0, p.after);
  ASSERT_TRUE(update.model);
  EXPECT_GT(update.model->scene().objects[1].extent_y, kTrueSide - 0.02 + 0.01) << "the head of the chain";
  EXPECT_EQ(update.model->scene().objects[2].extent_y, kTrueSide) << "its motion explained by object_1's growth";
  EXPECT_EQ(update.model->scene().objects[2].extent_x, kTrueSide);
  EXPECT_EQ(update.rollout_actions, 2) << "replayed once more, in the grown world";
}

// What the planning world predicts for kForward, with object_1 observed
// `further` metres on along +y than that.
Pushed observedFurther(const Scene& planning, double further)
{
  World world(WorldModel::build(planning, test::worldOptions()));
  Pushed p;
  p.before = world.state();
  EXPECT_TRUE(world.stepPhysics(kForward, world.worldModel().stepsFor(1.0)).ok);
  p.after = world.state();
  p.after.objects[1].position.y() += further;
  return p;
}

TEST(SizeGrowth, AnObjectGrowsByTheMotionThePredictionMissedAtMostTheStep)
{
  const Scene planning = pushedBox(0.01);
  for (const double further : {0.006, 0.05})
  {
    SizeGrowth growth = growthOn(planning);
    const Pushed p = observedFurther(planning, further);
    const auto grown = growth.observe(p.before, kForward, 1.0, p.after).model;
    ASSERT_TRUE(grown) << further;
    const ObjectSpec& box = grown->scene().objects[1];
    EXPECT_NEAR(box.extent_y, 0.01 + std::min(2.0 * further, kMaxGrowth), 1e-6)
        << further << ": along the missed motion, its face moved by half";
    EXPECT_NEAR(box.extent_x, 0.01, 1e-6) << further;
  }
  SizeGrowth growth = growthOn(planning);
  const Pushed p = observedFurther(planning, 0.8 * SizeGrowth::kSurprise);
  EXPECT_FALSE(growth.observe(p.before, kForward, 1.0, p.after).model) << "within kSurprise of the prediction";
}

TEST(SizeGrowth, AnObjectGrowsOnlyAsFarAsItFitsBesideItsNeighbour)
{
  Scene planning = pushedBox(0.01);
  const double room = 0.01;  // from the box's centre to its neighbour's footprint, once pushed
  const Pushed free = observedFurther(planning, 0.015);
  const ObjectPose& box_after = free.after.objects[1];
  // The neighbour just ahead of where the box is observed to end: in the
  // replay the box stops 2 cm short of it.
  planning.objects.push_back(test::box("object_2", box_after.position.x(), box_after.position.y() + room + 0.02));
  const Pushed p = observedFurther(planning, 0.015);
  ASSERT_NEAR(p.after.objects[1].position.y(), box_after.position.y(), 1e-3) << "the premise: the neighbour is not in the way";
  SizeGrowth growth = growthOn(planning);
  const auto grown = growth.observe(p.before, kForward, 1.0, p.after).model;
  ASSERT_TRUE(grown);
  const auto at = [](ObjectSpec o, const ObjectPose& pose)
  {
    o.pose = {pose.position.x(), pose.position.y(), pose.yaw()};
    return o;
  };
  const ObjectSpec& box = grown->scene().objects[1];
  EXPECT_FALSE(footprintsOverlap(at(box, p.after.objects[1]), at(grown->scene().objects[2], p.after.objects[2])));
  const double fits = 2.0 * (p.after.objects[2].position.y() - 0.02 - p.after.objects[1].position.y());
  EXPECT_LT(fits, 0.01 + 0.015) << "the premise: the whole growth would not fit";
  EXPECT_NEAR(box.extent_y, fits, 1e-4) << "it grows up to its neighbour";
}

// Blocking OR on a box the planning world has at a quarter of its size, in
// the way to the target: after the actions that push it, the planner plans
// on a larger box. With replan.size_growth 0, or overlapped, it does not.
double plannedGrowthAfterOnlineReplanning(PlannerOptions o)
{
  const auto scene = [](double side)
  {
    Scene s;
    s.objects = {test::box("target", 0.0, 0.1), test::box("object_1", 0.0, -0.12, 0.0, side)};
    return s;
  };
  const auto truth = WorldModel::build(scene(kTrueSide), test::worldOptions());
  const auto planning = WorldModel::build(scene(0.01), test::worldOptions());
  o.pbsto.threads = 2;
  o.replan.time_limit = 60.0;
  Pbsto planner(planning, o, planning->targetIndex());
  SimExecutionWorld world(truth, planning->scene(), 0.0, 1);
  runOnlineReplanning(planner, world, 1);
  const ObjectSpec& box = planner.model().scene().objects[1];
  return box.extent_x + box.extent_y - 2.0 * 0.01;  // both sides' growth
}

TEST(SizeGrowth, OnlineReplanningPlansOnTheGrownWorld)
{
  PlannerOptions o = test::shippedOptions();
  ASSERT_GT(o.replan.size_growth, 0.0) << "shipped on";
  EXPECT_GT(plannedGrowthAfterOnlineReplanning(o), SizeGrowth::kSurprise);
  o.replan.size_growth = 0.0;
  EXPECT_EQ(plannedGrowthAfterOnlineReplanning(o), 0.0);
  o = test::shippedOptions();
  o.replan.overlap = true;
  EXPECT_EQ(plannedGrowthAfterOnlineReplanning(o), 0.0) << "blocking OR only";
}

}  // namespace
}  // namespace gic

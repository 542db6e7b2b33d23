// Ours (pbsto.freeze_margin): objects out of the gripper's reach are frozen
// in a planning rollout and wake as a moving body comes near
// (frozen_objects.h). What matters is that the prediction stays the full
// model's where anything moves.
#include <gtest/gtest.h>

#include <stdexcept>

#include "grasp_in_clutter/core/physics/world.h"
#include "grasp_in_clutter/core/planning/straight_line.h"
#include "grasp_in_clutter/core/scene/random_scene.h"
#include "test_helpers.h"

namespace gic
{
namespace
{

constexpr double kMargin = 0.03;

// The gripper (at y = -0.29, heading +y) pushes the target at the centre;
// a box stands far to the side of its path.
std::shared_ptr<const WorldModel> buildPushAndFarBox()
{
  Scene s;
  s.objects = {test::cylinder("target", 0.0, 0.0), test::box("far_box", 0.22, 0.2)};
  return WorldModel::build(s, test::worldOptions());
}

double largestObjectGap(const WorldState& a, const WorldState& b)
{
  double gap = 0.0;
  for (size_t i = 0; i < a.objects.size(); ++i)
    gap = std::max(gap, (a.objects[i].position - b.objects[i].position).norm());
  return gap;
}

TEST(FrozenObjects, ObjectsOutOfReachFreezeAndStayWhereTheyRest)
{
  const auto model = buildPushAndFarBox();
  World world(model);
  world.enableFreezing(kMargin);
  world.freezeOutOfReach();
  EXPECT_EQ(world.frozenCount(), 2);  // the fingertips are 0.2 m from the target
  const WorldState before = world.state();
  ASSERT_TRUE(world.step(Control::Zero(), 5.0).ok);
  EXPECT_EQ(world.frozenCount(), 2);
  EXPECT_LT(largestObjectGap(before, world.state()), 1e-9);
  EXPECT_EQ(world.data()->ncon, 0);  // no contact left: the robot touches nothing either
}

TEST(FrozenObjects, APushPredictsWhatTheFullModelDoes)
{
  const auto model = buildPushAndFarBox();
  World full(model), frozen(model);
  frozen.enableFreezing(kMargin);
  frozen.freezeOutOfReach();
  const WorldState start = full.state();
  const Control push(0.0, 0.05, 0.0, 0.0);
  for (int t = 0; t < 6; ++t)
  {
    ASSERT_TRUE(full.step(push, 1.0).ok);
    ASSERT_TRUE(frozen.step(push, 1.0).ok);
    const WorldState a = full.state(), b = frozen.state();
    EXPECT_LT((a.robot - b.robot).norm(), 1e-5) << "after action " << t;
    EXPECT_LT(largestObjectGap(a, b), 1e-4) << "after action " << t;
  }
  EXPECT_EQ(frozen.frozenCount(), 1);  // the target woke; the box never came within reach
  EXPECT_GT((full.state().objects[0].position - start.objects[0].position).norm(), 0.05);  // it was pushed
}

// The target pushed, left at rest when the gripper backs away, freezes again
// where it rests, and wakes again when the gripper comes back for it: the
// whole way the prediction is the full model's.
TEST(FrozenObjects, AnObjectLeftAtRestFreezesAgainAndWakesForTheNextPush)
{
  const auto model = buildPushAndFarBox();
  World full(model), frozen(model);
  frozen.enableFreezing(kMargin);
  frozen.freezeOutOfReach();
  const auto both = [&](const Control& u, double seconds)
  {
    ASSERT_TRUE(full.step(u, seconds).ok);
    ASSERT_TRUE(frozen.step(u, seconds).ok);
    const WorldState a = full.state(), b = frozen.state();
    EXPECT_LT((a.robot - b.robot).norm(), 1e-5);
    // 0.06 mm after the first push (as in APushPredictsWhatTheFullModelDoes),
    // which the second push carries to 0.15 mm, frozen again or not.
    EXPECT_LT(largestObjectGap(a, b), 2e-4);
  };
  const Control push(0.0, 0.05, 0.0, 0.0), back(0.0, -0.05, 0.0, 0.0);
  both(push, 6.0);
  EXPECT_EQ(frozen.frozenCount(), 1);  // the target is awake, being pushed
  both(back, 3.0);
  both(Control::Zero(), 1.0);
  EXPECT_EQ(frozen.frozenCount(), 2);  // 15 cm behind the gripper, at rest: frozen again
  both(push, 6.0);
  EXPECT_EQ(frozen.frozenCount(), 1);  // woken by the second push
  EXPECT_GT(full.state().objects[0].position.y(), 0.1);  // pushed twice
}

// On random 15-object scenes: every object frozen at the end (never woken,
// or come to rest and frozen again) is within a millimetre of where the full
// model has it, and the gripper ends where the full model puts it.
TEST(FrozenObjects, OnlyObjectsThatStayPutAreLeftFrozen)
{
  RandomSceneOptions options;
  for (std::uint64_t seed = 0; seed < 4; ++seed)
  {
    const auto model = WorldModel::build(makeRandomScene(seed, options), test::worldOptions());
    World full(model), frozen(model);
    frozen.enableFreezing(kMargin);
    frozen.freezeOutOfReach();
    const WorldState start = full.state();
    const auto controls = straightLineControls(*model, start, model->targetIndex(), 8, 0.06, 1.0);
    for (const Control& u : controls)
    {
      ASSERT_TRUE(full.step(u, 1.0).ok);
      ASSERT_TRUE(frozen.step(u, 1.0).ok);
    }
    const Snapshot end = frozen.snapshot();
    const WorldState a = full.state(), b = frozen.state();
    EXPECT_GT(frozen.frozenCount(), 0) << "scene " << seed;
    for (int i = 0; i < model->objectCount(); ++i)
    {
      if (!end.frozen[i]) continue;
      EXPECT_LT((a.objects[i].position - b.objects[i].position).norm(), 1e-3)
          << "scene " << seed << ": object " << i << " is frozen away from where the full model has it";
    }
    EXPECT_LT((a.robot - b.robot).norm(), 1e-3) << "scene " << seed;
  }
}

TEST(FrozenObjects, ARestoredSnapshotFreezesTheSameAndRunsTheSame)
{
  const auto model = buildPushAndFarBox();
  World world(model);
  world.enableFreezing(kMargin);
  world.freezeOutOfReach();
  const Snapshot start = world.snapshot();
  const Control push(0.0, 0.05, 0.0, 0.0);
  ASSERT_TRUE(world.step(push, 5.0).ok);
  ASSERT_EQ(world.frozenCount(), 1);
  const WorldState first = world.state();
  world.restore(start);
  EXPECT_EQ(world.frozenCount(), 2);
  ASSERT_TRUE(world.step(push, 5.0).ok);
  EXPECT_EQ(world.state().robot, first.robot);
  EXPECT_EQ(largestObjectGap(world.state(), first), 0.0);
}

// MuJoCo resets the data of a step that blows up (mj_checkAcc calls
// mj_resetData), the frozen objects' held weights with it. A snapshot
// restored into such a world still runs as in a fresh one: a rollout never
// depends on what its world ran before, so that the plan does not depend on
// which worker rolled out what.
TEST(FrozenObjects, ASnapshotRestoredAfterMujocoResetTheDataRunsAsInAFreshWorld)
{
  const auto model = buildPushAndFarBox();
  World used(model), fresh(model);
  used.enableFreezing(kMargin);
  fresh.enableFreezing(kMargin);
  used.freezeOutOfReach();
  const Snapshot start = used.snapshot();
  ASSERT_EQ(used.frozenCount(), 2);
  mj_resetData(used.model(), used.data());  // what a blown-up step leaves
  const Control push(0.0, 0.05, 0.0, 0.0);
  for (World* w : {&used, &fresh})
  {
    w->restore(start);
    ASSERT_TRUE(w->step(push, 3.0).ok);
  }
  EXPECT_EQ(used.snapshot().qpos, fresh.snapshot().qpos);
  EXPECT_EQ(used.snapshot().frozen, fresh.snapshot().frozen);
  EXPECT_EQ(used.frozenCount(), fresh.frozenCount());
}

TEST(FrozenObjects, SetStateWakesEverything)
{
  const auto model = buildPushAndFarBox();
  World world(model);
  world.enableFreezing(kMargin);
  world.freezeOutOfReach();
  world.setState(world.state());
  EXPECT_EQ(world.frozenCount(), 0);
}

TEST(FrozenObjects, AMarginShorterThanOneStepsReachIsRefused)
{
  const auto model = buildPushAndFarBox();
  World world(model);
  try
  {
    world.enableFreezing(0.01);  // max_object_speed 1.5 m/s x 20 ms = 3 cm
    FAIL() << "expected std::invalid_argument";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("pbsto.freeze_margin"), std::string::npos) << e.what();
  }
}

TEST(FrozenObjects, AWorldWithExecutionNoiseDoesNotFreeze)
{
  const auto model = buildPushAndFarBox();
  World world(model);
  world.setVelocityNoise(0.01, 1);
  EXPECT_THROW(world.enableFreezing(kMargin), std::logic_error);
}

}  // namespace
}  // namespace gic

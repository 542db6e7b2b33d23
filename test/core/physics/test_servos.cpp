// The robot's servos (models/robot.xml, World::limitServoEffort): the effort
// limits of physics.servo_force_limit / servo_torque_limit, and the fingers'
// position control.
#include <gtest/gtest.h>

#include "grasp_in_clutter/core/physics/random_drive.h"
#include "grasp_in_clutter/core/physics/world.h"
#include "grasp_in_clutter/core/scene/random_scene.h"
#include "test_helpers.h"

namespace gic
{
namespace
{

std::shared_ptr<const WorldModel> emptyTable(const WorldOptions& options)
{
  Scene scene;
  scene.robot = {0.0, -0.29, M_PI / 2, 0.12};
  scene.objects = {test::cylinder("target", 0.2, 0.2)};
  return WorldModel::build(scene, options);
}

// From rest, the rotation servo with no limit reaches the commanded rate in
// one physics step, nearly: its effort B * u (200 * 0.5 = 100 N m) dwarfs
// the gripper's inertia. With a 28 N m limit the first step pushes with
// 28 N m, so it gains 28 / 100 of that rate; a second later it tracks the
// command all the same. The x servo likewise with a force limit.
TEST(Servos, AnEffortLimitCapsTheAccelerationNotTheSpeed)
{
  struct Case
  {
    int joint;
    double command;
  };
  for (const Case c : {Case{kRobotRotation, 0.5}, Case{kRobotX, 0.1}})
  {
    double first_rate[2], rate_after_a_second[2];
    for (int limited = 0; limited < 2; ++limited)
    {
      WorldOptions o = test::worldOptions();
      o.physics.servo_torque_limit = limited && c.joint == kRobotRotation ? 28.0 : 0.0;
      o.physics.servo_force_limit = limited && c.joint == kRobotX ? 200.0 : 0.0;
      World world(emptyTable(o));
      Control u = Control::Zero();
      u[c.joint] = c.command;
      const int dof = world.worldModel().robotDof(c.joint);
      ASSERT_TRUE(world.stepPhysics(u, 1).ok);
      first_rate[limited] = world.data()->qvel[dof];
      ASSERT_TRUE(world.step(u, 1.0).ok);
      rate_after_a_second[limited] = world.data()->qvel[dof];
    }
    const double B = c.joint == kRobotRotation ? 200.0 : 10000.0, limit = c.joint == kRobotRotation ? 28.0 : 200.0;
    EXPECT_GT(first_rate[0] / c.command, 0.85) << "joint " << c.joint;
    EXPECT_NEAR(first_rate[1] / first_rate[0], limit / (B * c.command), 0.03) << "joint " << c.joint;
    EXPECT_NEAR(rate_after_a_second[0] / c.command, 1.0, 1e-3) << "joint " << c.joint;
    EXPECT_NEAR(rate_after_a_second[1] / c.command, 1.0, 1e-3) << "joint " << c.joint;
  }
}

// config/world.yaml's values; a bad one is named in WorldOptionsFile.BadValueIsNamed.
TEST(Servos, TheConfigLimitsTheRotationAndTheTranslation)
{
  const WorldOptions o = test::worldOptions();
  EXPECT_EQ(o.physics.servo_torque_limit, 28.0);
  EXPECT_EQ(o.physics.servo_force_limit, 200.0);
}

// Random scenes with 24 other objects under the random drive (count_throws
// --objects 24): with the rotation's limit alone, the palm and a finger
// squeeze a wedged object out faster than physics.max_object_speed in these
// scenes; with the translation's limit too, in none of them.
TEST(Servos, TheTranslationLimitEndsTheThrowsOfADenseTable)
{
  RandomSceneOptions dense;
  dense.other_objects = 24;
  const auto throws = [&](const WorldOptions& options, std::uint64_t seed)
  {
    World world(WorldModel::build(makeRandomScene(seed, dense), options));
    int problems = 0;
    randomDrive(world, seed,
                [&](int, const StepResult& r)
                {
                  if (r.ok) return;
                  ++problems;
                  world.setState(world.state());  // drop the velocities, as count_throws does
                });
    return problems;
  };
  WorldOptions rotation_only = test::worldOptions();
  rotation_only.physics.servo_force_limit = 0.0;
  for (std::uint64_t seed : {1, 20, 26})
  {
    EXPECT_GT(throws(rotation_only, seed), 0) << "scene " << seed << " no longer throws: pick another";
    EXPECT_EQ(throws(test::worldOptions(), seed), 0) << "scene " << seed;
  }
}

// A zero opening rate holds the opening: a finger pushed in by more than the
// 10 N it pulls with gives way, and springs back once the push ends. (With
// the old velocity servo it stayed where it was pushed.)
TEST(Servos, APushedFingerSpringsBackToTheOpeningItHolds)
{
  const auto model = emptyTable(test::worldOptions());
  World world(model);
  const int left = mj_name2id(world.model(), mjOBJ_BODY, "finger_left");
  ASSERT_GE(left, 0);
  // Push the left finger inward (towards the right finger: the gripper faces
  // +y, so its left is -x) with 30 N for half a second.
  world.data()->xfrc_applied[6 * left + 0] = 30.0;
  ASSERT_TRUE(world.step(Control::Zero(), 0.5).ok);
  const double pushed = world.state().robot[kGripperOpening];
  EXPECT_LT(pushed, 0.11);
  world.data()->xfrc_applied[6 * left + 0] = 0.0;
  // Back at the 10 N the finger pulls with against its damping (0.05 m/s).
  ASSERT_TRUE(world.step(Control::Zero(), 2.0).ok);
  EXPECT_NEAR(world.state().robot[kGripperOpening], 0.12, 1e-3);
}

// The opening a world is set to is the one it holds, so a planning world
// started from an observed state keeps the observed opening.
TEST(Servos, TheFingersHoldTheOpeningTheWorldIsSetTo)
{
  const auto model = emptyTable(test::worldOptions());
  World world(model);
  WorldState s = world.state();
  s.robot[kGripperOpening] = 0.08;
  world.setState(s);
  ASSERT_TRUE(world.step(Control::Zero(), 1.0).ok);
  EXPECT_NEAR(world.state().robot[kGripperOpening], 0.08, 1e-4);
  // And a commanded rate moves the opening by rate * time (less the lag).
  ASSERT_TRUE(world.step(Control(0, 0, 0, 0.02), 1.0).ok);
  EXPECT_NEAR(world.state().robot[kGripperOpening], 0.10, 0.002);
}

}  // namespace
}  // namespace gic

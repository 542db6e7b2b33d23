// World::limitCommandsAsTheBase: the study's execution world, and the
// planner's worlds, take the plan's gripper velocities through the base
// controller's limits (config/robot.yaml), as the robot and the simulated
// stack do.
#include <gtest/gtest.h>

#include <fstream>

#include "grasp_in_clutter/core/base/robot_config.h"
#include "grasp_in_clutter/core/physics/world.h"
#include "grasp_in_clutter/core/study/sim_execution_world.h"
#include "test_helpers.h"

namespace gic
{
namespace
{

// Without the x and y servos' effort limit, which alone caps the free
// gripper's acceleration below the base's (test_servos.cpp), so that these
// tests see the base's limits.
std::shared_ptr<const WorldModel> emptyTable()
{
  Scene scene;
  scene.robot = {0.0, -0.29, M_PI / 2, 0.12};
  scene.objects = {test::cylinder("target", 0.2, 0.2)};
  WorldOptions options = test::worldOptions();
  options.physics.servo_force_limit = 0.0;
  return WorldModel::build(scene, options);
}

BaseConfig shippedBase()
{
  return loadBaseConfig(std::string(GIC_SOURCE_DIR) + "/config/robot.yaml");
}

Eigen::Vector3d gripperVelocity(const World& world)
{
  const WorldModel& m = world.worldModel();
  const mjtNum* v = world.data()->qvel;
  return {v[m.robotDof(0)], v[m.robotDof(1)], v[m.robotDof(2)]};
}

// config/robot.yaml: the Ridgeback's limits under the task's caps.
TEST(BaseConfig, ReadsTheMountAndTheLimitsUnderTheTaskCaps)
{
  const BaseConfig c = shippedBase();
  EXPECT_EQ(c.mount.x, 0.8);
  EXPECT_EQ(c.limits.max_linear, 0.5);  // task_limits, below the Ridgeback's 1.1
  EXPECT_EQ(c.limits.max_angular, 1.0);
  EXPECT_EQ(c.limits.max_linear_accel, 2.5);
  EXPECT_EQ(c.limits.max_angular_accel, 1.0);
}

TEST(BaseConfig, ABadLimitIsNamed)
{
  const std::string path = testing::TempDir() + "/robot_bad.yaml";
  std::ofstream(path) << "gripper_in_base: {x: 0.8, y: 0.0, yaw: 0.0}\n"
                         "limits: {max_linear: 1.1, max_linear_accel: -2.5, max_angular: 2.0, max_angular_accel: 1.0}\n";
  test::expectInputError([&] { loadBaseConfig(path); }, {"robot_bad.yaml", "limits.max_linear_accel", "positive"});
}

// A jump to 0.2 m/s: unlimited, the stiff x servo is there in one 20 ms
// step; through the base it gains 2.5 m/s^2 x 20 ms = 0.05 m/s a step and
// is there after four.
TEST(BaseLimitedCommands, AnActionStartsWithTheBasesAcceleration)
{
  const auto model = emptyTable();
  World free(model), limited(model);
  limited.limitCommandsAsTheBase(shippedBase().limits, shippedBase().mount);
  const Control u(0.2, 0.0, 0.0, 0.0);
  ASSERT_TRUE(free.stepPhysics(u, 1).ok);
  ASSERT_TRUE(limited.stepPhysics(u, 1).ok);
  EXPECT_GT(free.data()->qvel[model->robotDof(kRobotX)], 0.17);
  EXPECT_NEAR(limited.data()->qvel[model->robotDof(kRobotX)], 0.05, 0.005);
  ASSERT_TRUE(limited.stepPhysics(u, 4).ok);
  EXPECT_NEAR(limited.data()->qvel[model->robotDof(kRobotX)], 0.2, 0.005);
  // And the speed is capped, keeping the direction.
  ASSERT_TRUE(limited.step(Control(0.6, 0.6, 0.0, 0.0), 1.0).ok);
  const Eigen::Vector3d v = gripperVelocity(limited);
  EXPECT_NEAR(v.head<2>().norm(), 0.5, 0.005);
  EXPECT_NEAR(v.x(), v.y(), 1e-3);
}

// Turning the gripper in place swings the base around it: the turn rate
// grows at the base's 1 rad/s^2 (0.5 rad/s after half a second, not after a
// step), and the gripper's centre stays put all the while, so the limit
// works on the base's twist and maps back through the mount.
TEST(BaseLimitedCommands, ATurnInPlaceRampsAndTheGripperStaysPut)
{
  const auto model = emptyTable();
  World world(model);
  world.limitCommandsAsTheBase(shippedBase().limits, shippedBase().mount);
  const WorldState start = world.state();
  const Control turn(0.0, 0.0, 0.5, 0.0);
  ASSERT_TRUE(world.stepPhysics(turn, 10).ok);
  EXPECT_NEAR(gripperVelocity(world).z(), 0.2, 0.01);
  ASSERT_TRUE(world.stepPhysics(turn, 20).ok);
  EXPECT_NEAR(gripperVelocity(world).z(), 0.5, 0.01);
  EXPECT_LT(gripperVelocity(world).head<2>().norm(), 1e-3);
  EXPECT_LT((world.state().robot.head<2>() - start.robot.head<2>()).norm(), 2e-3);
}

// setState puts the robot at rest, and the base with it: the next command
// ramps from zero again.
TEST(BaseLimitedCommands, SetStateStartsTheBaseFromRest)
{
  const auto model = emptyTable();
  World world(model);
  world.limitCommandsAsTheBase(shippedBase().limits, shippedBase().mount);
  const WorldState start = world.state();
  const Control u(0.2, 0.0, 0.0, 0.0);
  ASSERT_TRUE(world.step(u, 0.5).ok);
  world.setState(start);
  ASSERT_TRUE(world.stepPhysics(u, 1).ok);
  EXPECT_NEAR(world.data()->qvel[model->robotDof(kRobotX)], 0.05, 0.005);
}

// The study's execution world limits when given a base, and only then.
TEST(BaseLimitedCommands, TheStudysExecutionWorldLimitsWithABase)
{
  const auto model = emptyTable();
  const Scene& scene = model->scene();
  std::string problem;
  for (const bool with_base : {false, true})
  {
    SimExecutionWorld execution(model, scene, 0.0, 1,
                                with_base ? std::optional(shippedBase()) : std::nullopt);
    ASSERT_TRUE(execution.execute(Control(0.2, 0.0, 0.0, 0.0), 0.02, problem)) << problem;
    const double v = execution.world().data()->qvel[model->robotDof(kRobotX)];
    if (with_base)
      EXPECT_NEAR(v, 0.05, 0.005);
    else
      EXPECT_GT(v, 0.17);
  }
}

// The planner's worlds freeze and limit alike (Pbsto's base): a rollout
// that freezes what it cannot reach moves the robot as the execution world
// does.
TEST(BaseLimitedCommands, AWorldThatFreezesLimitsAlike)
{
  const auto model = emptyTable();
  World execution(model), planning(model);
  planning.enableFreezing(0.03);
  for (World* w : {&execution, &planning}) w->limitCommandsAsTheBase(shippedBase().limits, shippedBase().mount);
  planning.freezeOutOfReach();
  const Control fast_turn(0.4, 0.3, 0.8, 0.0);
  ASSERT_TRUE(execution.step(fast_turn, 1.0).ok);
  ASSERT_TRUE(planning.step(fast_turn, 1.0).ok);
  EXPECT_LT((execution.state().robot - planning.state().robot).norm(), 1e-9);
  // The base's speed (the gripper's 0.5 m/s and the swing of its 0.8 m
  // mount) is over 0.5 m/s: the whole twist is slowed.
  EXPECT_LT(gripperVelocity(planning).z(), 0.5);
}

// A restored snapshot carries the robot's velocity, and the base goes on from
// it: a rollout of the action under way does not start it again from rest.
TEST(BaseLimitedCommands, RestoreGoesOnFromTheRobotsVelocity)
{
  const auto model = emptyTable();
  World world(model);
  world.limitCommandsAsTheBase(shippedBase().limits, shippedBase().mount);
  const Control u(0.2, 0.0, 0.0, 0.0);
  ASSERT_TRUE(world.step(u, 0.5).ok);
  const Snapshot moving = world.snapshot();
  ASSERT_TRUE(world.step(Control::Zero(), 0.5).ok);
  world.restore(moving);
  ASSERT_TRUE(world.stepPhysics(u, 1).ok);
  EXPECT_NEAR(world.data()->qvel[model->robotDof(kRobotX)], 0.2, 0.005);
}

}  // namespace
}  // namespace gic

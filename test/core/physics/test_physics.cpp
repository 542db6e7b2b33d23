// The physics settings of config/world.yaml, checked for what the planner
// relies on: no instability, objects that stay put, a robot that does what
// it is told.
#include <gtest/gtest.h>

#include "grasp_in_clutter/core/physics/random_drive.h"
#include "grasp_in_clutter/core/physics/world.h"
#include "grasp_in_clutter/core/scene/random_scene.h"
#include "grasp_in_clutter/core/scene/uncertainty.h"
#include "test_helpers.h"

namespace gic
{
namespace
{

// 60 simulated seconds per scene of random velocity commands (randomDrive:
// new every 0.5 s, up to 0.1 m/s, 0.5 rad/s) with high execution noise: no MuJoCo
// warning and no NaN. The fast-object check is off here: these commands
// open and close the fingers at random, and fingers squeezing an object
// throw it at 1.6-3 m/s in scenes 0, 2 and 3 (docs/notebook/levers.md, "What failed in the old study, and why"), which is
// what physics.max_object_speed reports in planning and execution.
TEST(Physics, RandomControlsForSixtySecondsStayStable)
{
  for (std::uint64_t seed : {0u, 1u, 2u})
  {
    WorldOptions options = test::worldOptions();
    options.physics.max_object_speed = 0.0;
    const auto model = WorldModel::build(makeRandomScene(seed), options);
    World world(model);
    world.setVelocityNoise(Uncertainty::high().executionVelocityNoise(), seed);
    int problems = 0;
    randomDrive(world, seed,
                [&](int command, const StepResult& r)
                {
                  if (!r.ok && problems++ == 0)
                    ADD_FAILURE() << "seed " << seed << ", command " << command << ": " << r.problem;
                });
    EXPECT_EQ(problems, 0) << "seed " << seed;
    EXPECT_NEAR(world.time(), 60.0, 1e-6);
  }
}

// Objects at rest, no control, no noise: every object moves < 1 mm in 10 s.
TEST(Physics, ObjectsAtRestStayPut)
{
  for (std::uint64_t seed : {0u, 1u, 2u, 3u})
  {
    const auto model = WorldModel::build(makeRandomScene(seed), test::worldOptions());
    World world(model);
    const WorldState start = world.state();
    ASSERT_TRUE(world.step(Control::Zero(), 10.0).ok);
    const WorldState end = world.state();
    for (int i = 0; i < model->objectCount(); ++i)
      EXPECT_LT((end.objects[i].position - start.objects[i].position).norm(), 1e-3)
          << "seed " << seed << " " << model->scene().objects[i].name;
  }
}

// With nothing in the way the robot tracks each commanded velocity within
// 5% over one 1 s action, from rest.
TEST(Physics, UnobstructedRobotTracksCommandedVelocity)
{
  Scene scene;
  scene.robot = {0.0, -0.40, M_PI / 2, 0.06};
  scene.objects = {test::cylinder("target", 0.2, 0.2)};
  const auto model = WorldModel::build(scene, test::worldOptions());
  const Control commands[] = {{0.04, 0, 0, 0}, {0, -0.04, 0, 0}, {0.03, 0.03, 0, 0},
                              {0, 0, 0.3, 0},  {0, 0, 0, 0.02},  {0.05, 0, -0.2, -0.02}};
  for (const Control& u : commands)
  {
    World world(model);
    const WorldState before = world.state();
    ASSERT_TRUE(world.step(u, 1.0).ok);
    const Eigen::Vector4d moved = world.state().robot - before.robot;
    for (int j = 0; j < 4; ++j)
    {
      if (u[j] == 0.0)
        EXPECT_NEAR(moved[j], 0.0, 1e-4) << "joint " << j;
      else
        EXPECT_NEAR(moved[j] / u[j], 1.0, 0.05) << "joint " << j << " command " << u.transpose();
    }
  }
}

}  // namespace
}  // namespace gic

#include <gtest/gtest.h>

#include "grasp_in_clutter/core/physics/world.h"
#include "grasp_in_clutter/core/planning/straight_line.h"
#include "grasp_in_clutter/core/scene/random_scene.h"
#include "test_helpers.h"

namespace gic
{
namespace
{

std::shared_ptr<const WorldModel> buildTwoObjects()
{
  Scene s;
  s.objects = {test::cylinder("target", 0.0, 0.0), test::box("object_1", 0.15, 0.15)};
  return WorldModel::build(s, test::worldOptions());
}

TEST(World, StartsInTheScenesState)
{
  const auto model = buildTwoObjects();
  World world(model);
  const WorldState s = world.state();
  EXPECT_NEAR(s.robot[kRobotY], -0.29, 1e-12);
  EXPECT_NEAR(s.robot[kRobotRotation], M_PI / 2, 1e-12);
  EXPECT_NEAR(s.robot[kGripperOpening], 0.12, 1e-12);
  EXPECT_NEAR(s.objects[1].position.x(), 0.15, 1e-12);
  EXPECT_NEAR(s.objects[1].position.z(), 0.02, 1e-12);  // half its height: on the table
  EXPECT_EQ(model->targetIndex(), 0);
}

TEST(World, SetStateThenStateGivesItBack)
{
  const auto model = buildTwoObjects();
  World world(model);
  WorldState s = world.state();
  s.robot << 0.05, -0.2, 0.3, 0.08;
  s.objects[1].position << 0.1, -0.1, 0.02;
  s.objects[1].orientation = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ());
  world.setState(s);
  const WorldState back = world.state();
  EXPECT_TRUE(back.robot.isApprox(s.robot, 1e-12));
  EXPECT_TRUE(back.objects[1].position.isApprox(s.objects[1].position, 1e-12));
  EXPECT_NEAR(back.objects[1].yaw(), 0.7, 1e-12);
}

TEST(World, RestoredSnapshotContinuesBitForBit)
{
  const auto model = WorldModel::build(makeRandomScene(1), test::worldOptions());
  World world(model);
  const auto controls = straightLineControls(*model, world.state(), 0, 6, 0.06, 1.0);
  world.step(controls[0], 1.0);
  const Snapshot middle = world.snapshot();
  for (size_t i = 1; i < controls.size(); ++i) world.step(controls[i], 1.0);
  const WorldState first = world.state();
  world.restore(middle);
  for (size_t i = 1; i < controls.size(); ++i) world.step(controls[i], 1.0);
  const WorldState second = world.state();
  for (size_t i = 0; i < first.objects.size(); ++i)
    EXPECT_EQ(first.objects[i].position, second.objects[i].position) << i;
  EXPECT_EQ(first.robot, second.robot);
}

TEST(World, VelocityNoiseIsSeededAndOffAtZero)
{
  const auto model = WorldModel::build(makeRandomScene(2), test::worldOptions());
  auto run = [&](double beta, std::uint64_t seed)
  {
    World world(model);
    world.setVelocityNoise(beta, seed);
    for (int i = 0; i < 3; ++i) world.step(Control(0, 0.04, 0, 0), 1.0);
    return world.state();
  };
  EXPECT_EQ(run(0.009, 5).objects[3].position, run(0.009, 5).objects[3].position);
  EXPECT_NE(run(0.009, 5).objects[3].position, run(0.009, 6).objects[3].position);
  EXPECT_EQ(run(0.0, 5).objects[3].position, run(0.0, 6).objects[3].position);
}

// physics.max_object_speed: an object thrown at 5 m/s (what a contact glitch
// does) makes the step report a problem naming it; 0 switches the check off.
TEST(World, AnObjectThrownFasterThanAnyPushIsAProblem)
{
  for (double limit : {2.0, 0.0})
  {
    Scene s;
    s.objects = {test::cylinder("target", 0.0, 0.0), test::box("object_1", 0.15, 0.15)};
    WorldOptions o = test::worldOptions();
    o.physics.max_object_speed = limit;
    World world(WorldModel::build(s, o));
    world.data()->qvel[world.worldModel().objectAddress(1).dof] = 5.0;
    const StepResult r = world.stepPhysics(Control::Zero(), 1);
    if (limit > 0.0)
    {
      EXPECT_FALSE(r.ok);
      EXPECT_NE(r.problem.find("object_1"), std::string::npos) << r.problem;
    }
    else
    {
      EXPECT_TRUE(r.ok) << r.problem;
    }
  }
}

TEST(Predicates, PregraspRegionIsAroundTheGraspPoint)
{
  const auto model = buildTwoObjects();
  WorldState s = model->initialState();
  const double reach = model->gripper().grasp_point;  // 0.05 m, models/robot.xml
  EXPECT_NEAR(reach, 0.05, 1e-12);
  // Gripper facing +y with the grasp point on the target: inside.
  s.robot << 0.0, -reach, M_PI / 2, 0.12;
  EXPECT_TRUE(model->inPregrasp(s, 0));
  // 1.9 cm short along the fingers: inside; 2.1 cm: outside.
  s.robot[kRobotY] = -reach - 0.019;
  EXPECT_TRUE(model->inPregrasp(s, 0));
  s.robot[kRobotY] = -reach - 0.021;
  EXPECT_FALSE(model->inPregrasp(s, 0));
  // 1.9 cm to the side: inside; 2.1 cm: outside.
  s.robot << 0.019, -reach, M_PI / 2, 0.12;
  EXPECT_TRUE(model->inPregrasp(s, 0));
  s.robot[kRobotX] = 0.021;
  EXPECT_FALSE(model->inPregrasp(s, 0));
  // Facing away: outside.
  s.robot << 0.0, -reach, -M_PI / 2, 0.12;
  EXPECT_FALSE(model->inPregrasp(s, 0));
  // A target lying on its side is not graspable.
  s.robot << 0.0, -reach, M_PI / 2, 0.12;
  s.objects[0].orientation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX());
  EXPECT_FALSE(model->inPregrasp(s, 0));
  EXPECT_TRUE(model->objectToppled(s, 0));
}

// Gripper facing +y, grasp point on a 3 cm box target at the origin, 12 cm
// open: the fingers sweep |x| <= 0.06, y from -0.04 (palm front) to 0.04 (tips).
TEST(Predicates, OnlyTheTargetBetweenTheFingers)
{
  auto check = [](double x, double y)
  {
    Scene s;
    s.objects = {test::box("target", 0.0, 0.0, 0.0, 0.03), test::box("object_1", x, y)};
    const auto model = WorldModel::build(s, test::worldOptions());
    WorldState state = model->initialState();
    state.robot << 0.0, -model->gripper().grasp_point, M_PI / 2, 0.12;
    return model->clutterBetweenFingers(state, 0) == 0.0;
  };
  EXPECT_FALSE(check(0.045, 0.0));  // beside the target, inside the left finger
  EXPECT_TRUE(check(0.09, 0.0));    // outside the fingers (0.07 to 0.11)
  EXPECT_FALSE(check(0.0, 0.05));   // in front, reaching in past the tips
  EXPECT_TRUE(check(0.0, 0.07));    // in front, clear of the tips
}

TEST(Predicates, OffTableAndToppled)
{
  const auto model = buildTwoObjects();
  WorldState s = model->initialState();
  EXPECT_FALSE(model->objectOffTable(s, 1));
  EXPECT_FALSE(model->objectToppled(s, 1));
  s.objects[1].position.x() = 0.301;
  EXPECT_TRUE(model->objectOffTable(s, 1));
  EXPECT_EQ(model->objectsOffTable(s), std::vector<std::string>{"object_1"});
  s.objects[1].position << 0.1, 0.1, -0.05;  // fell through or is falling
  EXPECT_TRUE(model->objectOffTable(s, 1));
  s.objects[1].position << 0.1, 0.1, 0.02;
  s.objects[1].orientation = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY());
  EXPECT_FALSE(model->objectToppled(s, 1));
  s.objects[1].orientation = Eigen::AngleAxisd(0.9, Eigen::Vector3d::UnitY());
  EXPECT_TRUE(model->objectToppled(s, 1));
}

TEST(World, PushedOffTheEdgeIsDetected)
{
  // A box near the edge in front of the gripper, pushed straight through it.
  Scene scene;
  scene.robot = {0.0, 0.15, M_PI / 2, 0.02};
  scene.objects = {test::cylinder("target", -0.2, -0.2), test::box("object_1", 0.0, 0.26)};
  const auto model = WorldModel::build(scene, test::worldOptions());
  World world(model);
  for (int i = 0; i < 4 && model->objectsOffTable(world.state()).empty(); ++i)
    ASSERT_TRUE(world.step(Control(0, 0.1, 0, 0), 1.0).ok);
  EXPECT_EQ(model->objectsOffTable(world.state()), std::vector<std::string>{"object_1"});
}

TEST(World, ClosingOnTheTargetTouchesItWithBothFingers)
{
  Scene scene;
  scene.robot = {0.0, -0.05, M_PI / 2, 0.12};  // grasp point on the target
  scene.objects = {test::cylinder("target", 0.0, 0.0), test::box("object_1", 0.2, 0.2)};
  const auto model = WorldModel::build(scene, test::worldOptions());
  World world(model);
  ASSERT_TRUE(model->inPregrasp(world.state(), 0));
  EXPECT_FALSE(world.fingersTouch(0));
  ASSERT_TRUE(world.step(Control(0, 0, 0, -0.1), 1.0).ok);
  EXPECT_TRUE(world.fingersTouch(0));
  // The fingers stop on the cylinder: the opening is its diameter.
  EXPECT_NEAR(world.state().robot[kGripperOpening], 0.07, 0.003);
}

// A measured height (a mocap pivot, a size estimate) does not float or sink
// an upright object in the planning world; a tilted one keeps its pose.
TEST(WorldModel, UprightObjectsAreSeatedAtHalfTheirHeight)
{
  const auto model = buildTwoObjects();
  WorldState x = model->initialState();
  x.objects[0].position.z() += 0.02;
  x.objects[1].position.z() -= 0.01;
  x.objects[1].orientation = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX());  // tilted past 0.3 rad
  const double tilted_z = x.objects[1].position.z();
  model->seatUprightObjects(x);
  EXPECT_DOUBLE_EQ(x.objects[0].position.z(), 0.5 * model->scene().objects[0].height);
  EXPECT_DOUBLE_EQ(x.objects[1].position.z(), tilted_z);
}

TEST(World, NonFiniteControlIsRefused)
{
  const auto model = buildTwoObjects();
  World world(model);
  const StepResult r = world.step(Control(std::nan(""), 0, 0, 0), 1.0);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.problem.find("not finite"), std::string::npos);
  EXPECT_EQ(world.time(), 0.0);
}

// A resized copy is the model the compiler makes of the resized scene: the
// geom's size, its bounding sphere and the body's inertia, box and cylinder.
TEST(WorldModelResized, IsTheCompiledModelOfTheResizedScene)
{
  Scene s;
  ObjectSpec tall = test::box("object_1", 0.1, 0.1, 0.3, 0.04);
  tall.extent_y = 0.06;
  tall.height = 0.09;
  s.objects = {test::cylinder("target", 0.0, 0.0), tall};
  const auto model = WorldModel::build(s, test::worldOptions());
  Scene bigger = s;
  bigger.objects[0].radius = 0.045;
  bigger.objects[1].extent_x = 0.055;
  bigger.objects[1].extent_y = 0.035;
  const auto compiled = WorldModel::build(bigger, test::worldOptions());
  const auto resized = model->resized(0, bigger.objects[0])->resized(1, bigger.objects[1]);
  const mjModel* a = compiled->model();
  const mjModel* b = resized->model();
  for (int i = 0; i < 2; ++i)
  {
    const auto& o = resized->objectAddress(i);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(b->geom_size[3 * o.geom + k], a->geom_size[3 * o.geom + k], 1e-12) << i << " size " << k;
      EXPECT_NEAR(b->body_inertia[3 * o.body + k], a->body_inertia[3 * o.body + k], 1e-9) << i << " inertia " << k;
    }
    EXPECT_NEAR(b->geom_rbound[o.geom], a->geom_rbound[o.geom], 1e-12) << i;
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(b->body_invweight0[2 * o.body + k], a->body_invweight0[2 * o.body + k], 1e-9) << i;
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(b->dof_invweight0[o.dof + k], a->dof_invweight0[o.dof + k], 1e-9) << i;
    EXPECT_EQ(resized->scene().objects[i].radius, bigger.objects[i].radius);
    EXPECT_EQ(resized->scene().objects[i].extent_x, bigger.objects[i].extent_x);
  }
  EXPECT_EQ(model->scene().objects[0].radius, s.objects[0].radius);  // the original is unchanged
}

}  // namespace
}  // namespace gic

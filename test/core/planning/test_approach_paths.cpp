#include <gtest/gtest.h>

#include <cmath>

#include "grasp_in_clutter/core/physics/world.h"
#include "grasp_in_clutter/core/planning/approach_paths.h"
#include "grasp_in_clutter/core/planning/pbsto.h"
#include "grasp_in_clutter/core/planning/replanning.h"
#include "grasp_in_clutter/core/planning/straight_line.h"
#include "grasp_in_clutter/core/scene/scene_file.h"
#include "grasp_in_clutter/core/study/sim_execution_world.h"
#include "test_helpers.h"

namespace gic
{
namespace
{

// The target at the origin, the gripper 40 cm before it, and a box 13 cm
// before it and 5 cm beside the straight line, inside the open fingers' span
// (models/scenes/two_objects.yaml with the box moved): the neighbour the
// study's not-held runs had pushed up against the target.
std::shared_ptr<const WorldModel> boxInTheWay()
{
  Scene scene = loadSceneFile(std::string(GIC_SOURCE_DIR) + "/models/scenes/two_objects.yaml");
  scene.objects[1].pose = {0.05, -0.13, 0.3};
  return WorldModel::build(scene, test::worldOptions());
}

// Where the controls take the robot if nothing is in the way.
Eigen::Vector3d endPose(const WorldState& x, const std::vector<Control>& controls, double dt)
{
  Eigen::Vector3d pose = x.robot.head<3>();
  for (const Control& u : controls) pose += u.head<3>() * dt;
  return pose;
}

TEST(ApproachPaths, AngleZeroIsThePapersStraightLine)
{
  const auto model = boxInTheWay();
  const WorldState x = model->initialState();
  const auto straight = straightLineControls(*model, x, 0, 6, 0.04, 1.0);
  const auto approach = approachControls(*model, x, 0, {0.0, 0.1}, 6, 0.04, 1.0);
  ASSERT_EQ(approach.size(), straight.size());
  for (size_t t = 0; t < straight.size(); ++t) EXPECT_EQ(approach[t], straight[t]) << t;
}

TEST(ApproachPaths, EndOnTheTargetTurnedByTheAngleAtTheSpeed)
{
  const auto model = boxInTheWay();
  const WorldState x = model->initialState();
  const Eigen::Vector2d target = x.objects[0].position.head<2>();
  const double straight = std::atan2(target.y() - x.robot[kRobotY], target.x() - x.robot[kRobotX]);
  for (double angle : {-1.0, -0.5, 0.5, 1.0})
  {
    const auto controls = approachControls(*model, x, 0, {angle, 0.1}, 6, 0.04, 1.0);
    const double heading = straight + angle;
    const Eigen::Vector3d end = endPose(x, controls, 1.0);
    const Eigen::Vector2d goal =
        target - model->gripper().grasp_point * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    EXPECT_NEAR(end.x(), goal.x(), 1e-9) << angle;
    EXPECT_NEAR(end.y(), goal.y(), 1e-9) << angle;
    EXPECT_NEAR(std::remainder(end.z() - heading, 2.0 * M_PI), 0.0, 1e-9) << angle;
    // It passes the via point, 10 cm behind the goal pose on the heading.
    const Eigen::Vector2d via = goal - 0.1 * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    Eigen::Vector2d palm = x.robot.head<2>();
    double nearest = (palm - via).norm();
    for (const Control& u : controls)
    {
      EXPECT_LE(u.head<2>().norm(), 0.04 + 1e-12) << angle;
      EXPECT_EQ(u[kGripperOpening], 0.0);
      palm += u.head<2>();
      nearest = std::min(nearest, (palm - via).norm());
    }
    EXPECT_LT(nearest, 1e-9) << angle;
    // A longer way than the straight line's 6 actions, none of them wasted.
    EXPECT_GT(controls.size(), 6u) << angle;
  }
}

// The straight line shoves the box up against the target, between the
// fingers (and the box pushes the target on, out of the pregrasp region); a
// path from another side reaches the target with the fingers clear.
TEST(ApproachPaths, AnotherSideLeavesTheNeighbourOutOfTheFingers)
{
  const auto model = boxInTheWay();
  World world(model);
  const WorldState x = model->initialState();
  auto endState = [&](const std::vector<Control>& controls)
  {
    world.setState(x);
    for (const Control& u : controls) EXPECT_TRUE(world.step(u, 1.0).ok);
    return world.state();
  };
  const WorldState straight = endState(straightLineControls(*model, x, 0, 10, 0.04, 1.0));
  EXPECT_GT(model->clutterBetweenFingers(straight, 0), 0.0);
  // from the side away from the box
  const WorldState side = endState(approachControls(*model, x, 0, {-0.5, 0.1}, 6, 0.04, 1.0));
  EXPECT_TRUE(model->inPregrasp(side, 0));
  EXPECT_EQ(model->clutterBetweenFingers(side, 0), 0.0);
}

// Line 1 with the approaches as alternatives: the same plan on 1, 2 and 3
// threads (each alternative is its own task; ties go to the first).
TEST(ApproachPaths, TheSamePlanOnAnyNumberOfThreads)
{
  const auto model = boxInTheWay();
  const WorldState x = model->initialState();
  std::vector<std::vector<Control>> alternatives;
  for (double angle : {-0.5, 0.5, -1.0, 1.0})
    alternatives.push_back(approachControls(*model, x, 0, {angle, 0.1}, 6, 0.04, 1.0));
  const auto straight = straightLineControls(*model, x, 0, 6, 0.04, 1.0);
  std::vector<PbstoResult> results;
  for (int threads : {1, 2, 3})
  {
    PlannerOptions o = test::shippedOptions(0);
    o.pbsto.threads = threads;
    results.push_back(Pbsto(model, o, 0).optimize(x, straight, 3, 5, alternatives));
  }
  for (int i = 1; i < 3; ++i)
  {
    ASSERT_NO_FATAL_FAILURE(test::expectSamePlan(results[i], results[0]));
    EXPECT_EQ(results[i].rollouts, results[0].rollouts) << i;
  }
}

PlannerOptions options(bool approaches)
{
  PlannerOptions o = test::shippedOptions(0);
  o.pbsto.threads = 2;
  if (!approaches) o.approach.angles.clear();
  return o;
}

// The lever in both positions, through OR without uncertainty and without
// PBSTO's sampling (0 iterations: each plan is the cheapest of line 1's
// rollouts): with the approaches the gripper closes on the target alone; with
// the straight line alone (the paper) the box is between the fingers.
TEST(ApproachPaths, TheLeverDecidesWhatIsBetweenTheFingersAtTheClosing)
{
  for (bool approaches : {false, true})
  {
    const auto model = boxInTheWay();
    PlannerOptions o = options(approaches);
    o.replan.grasp_attempts = 1;
    o.replan.many_iterations = o.replan.few_iterations = o.feasibility.backoff_iterations = 0;
    o.feasibility.clear_before_target = false;  // it would back off from the box the line pushes
    Pbsto planner(model, o, 0);
    struct Recording : SimExecutionWorld
    {
      using SimExecutionWorld::SimExecutionWorld;
      bool closeGripper(int object, const Control& closing, double duration) override
      {
        before_closing = trueState();
        return SimExecutionWorld::closeGripper(object, closing, duration);
      }
      WorldState before_closing;
    } world(model, model->scene(), 0.0, 1);
    const RunResult r = runOnlineReplanning(planner, world, 1, {});
    ASSERT_NE(r.outcome, Outcome::kError) << r.message;
    ASSERT_FALSE(world.before_closing.objects.empty()) << "never closed: " << r.message;
    EXPECT_EQ((model->clutterBetweenFingers(world.before_closing, 0) == 0.0), approaches) << approaches;
  }
}

}  // namespace
}  // namespace gic

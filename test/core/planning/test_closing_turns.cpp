#include <gtest/gtest.h>

#include <cmath>

#include "grasp_in_clutter/core/planning/closing_turns.h"
#include "grasp_in_clutter/core/planning/replanning.h"
#include "grasp_in_clutter/core/study/sim_execution_world.h"
#include "test_helpers.h"

namespace gic {
namespace {

// The gripper open (12 cm) and facing +y with its grasp point on the target,
// a 4 cm box, and a 3 cm box resting against the target's side, between the
// fingers: the state before the closing in the study's not-held runs.
Scene neighbourAgainstTheSide() {
  Scene scene;
  scene.table = {0.6, 0.6};
  scene.robot = {0.0, -0.05, M_PI / 2, 0.12};
  scene.objects = {test::box("target", 0.0, 0.0), test::box("object_1", 0.0355, 0.0, 0.0, 0.03)};
  return scene;
}

TEST(ClosingTurns, EndWithTheGraspPointOnTheObjectTurnedByTheAngle) {
  const auto model = WorldModel::build(neighbourAgainstTheSide(), test::worldOptions());
  WorldState x = model->initialState();
  x.objects[0].position.head<2>() << 0.01, 0.005;  // off the grasp point, still in the pre-grasp region
  const double reach = model->gripper().grasp_point;
  for (double angle : {0.0, M_PI / 6, -M_PI / 2, M_PI}) {
    const auto controls = turnAboutObject(*model, x, 0, angle, 4, 0.25);
    ASSERT_EQ(controls.size(), 4u);
    Eigen::Vector3d pose = x.robot.head<3>();
    for (const Control& u : controls) {
      pose += u.head<3>() * 0.25;
      EXPECT_EQ(u[kGripperOpening], 0.0);
      // After each control the grasp point is on the centre: the gripper goes round it.
      const Eigen::Vector2d grasp = pose.head<2>() + reach * Eigen::Vector2d(std::cos(pose.z()), std::sin(pose.z()));
      EXPECT_NEAR((grasp - x.objects[0].position.head<2>()).norm(), 0.0, 1e-12) << angle;
    }
    EXPECT_NEAR(pose.z(), x.robot[kRobotRotation] + angle, 1e-12);
  }
}

// replan.close_turns_deg, both positions. Off: the fingers close on the
// neighbour and the target, and the gripper holds the target with one finger
// only. On: the planning world predicts that, and that a turn about the target
// puts the neighbour out of the fingers' way; the gripper turns, then holds.
TEST(ClosingTurns, TurnToAClosingThatHoldsOnlyWhenAsked) {
  for (bool on : {false, true}) {
    const Scene scene = neighbourAgainstTheSide();
    const auto model = WorldModel::build(scene, test::worldOptions());
    PlannerOptions o = loadPlannerOptions(std::string(GIC_SOURCE_DIR) + "/config/planner.yaml");
    o.pbsto.threads = 2;
    o.replan.many_iterations = 0;
    o.replan.grasp_attempts = 1;
    o.replan.close_turns.clear();
    if (on) o.replan.close_turns = {M_PI / 2, -M_PI / 2};
    Pbsto planner(model, o, model->targetIndex());
    SimExecutionWorld world(model, scene, 0.0, 1);
    const RunResult r = runOnlineReplanning(planner, world, 1, {});
    if (on) {
      EXPECT_EQ(r.outcome, Outcome::kSucceeded) << r.message;
      EXPECT_TRUE(r.grasped);
      EXPECT_EQ(r.closing_turns, 1);
    } else {
      EXPECT_EQ(r.outcome, Outcome::kNotHeld) << r.message;
      EXPECT_EQ(r.closing_turns, 0);
    }
    EXPECT_EQ(r.replans, 0) << "the gripper starts in the pre-grasp region";
  }
}

}  // namespace
}  // namespace gic

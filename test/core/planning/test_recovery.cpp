// The recovery policy (recovery.h): when OR and NR back off and plan
// afresh (stuck, objects between the fingers, clutter before the target)
// and which sides a fresh plan leaves out.
#include "replanning_fixtures.h"

namespace gic
{
namespace
{

// feasibility.stuck_replans: re-plans that never reach the goal (here the
// speed is too low for six actions to get there, and no samples are drawn)
// make OR back off along its heading once `patience` of them ran in a row;
// with 0 it never backs off.
TEST(OnlineReplanning, BacksOffWhenStuckOnlyWhenAsked)
{
  for (int patience : {0, 3})
  {
    PlannerOptions o = slowLineOnly(12.0);
    o.feasibility.stuck_replans = patience;
    o.feasibility.backoff_clear_distance = 0.0;  // every back-off the same 5 cm
    Rig s(twoObjects(), o);
    int backoffs = 0;
    RunHooks hooks;
    hooks.on_step = [&](const Control& u, const WorldState&)
    {
      // facing +y: a back-off is -backoff_distance / 1 s along y
      backoffs += std::abs(u[kRobotY] + o.feasibility.backoff_distance) < 1e-9;
    };
    const RunResult r = runOnlineReplanning(s.planner, s.world, 1, hooks);
    EXPECT_EQ(r.outcome, Outcome::kTimedOut) << r.message;
    if (patience == 0)
      EXPECT_EQ(backoffs, 0);
    else
      EXPECT_GE(backoffs, 1);
    // The result names each back-off's rule and when it came.
    EXPECT_EQ(static_cast<int>(r.back_offs.size()), backoffs);
    for (const BackOff& b : r.back_offs) EXPECT_EQ(b.reason, BackOffReason::kStuck) << "at action " << b.at_action;
    if (patience > 0 && !r.back_offs.empty()) EXPECT_GE(r.back_offs.front().at_action, patience);
  }
}

// feasibility.backoff_clear_distance, both positions: after a closing that
// does not hold, the gripper backs off with a 3 cm box beside the target
// between its fingers (3.5 to 6.5 cm along them). Off: the usual 5 cm. On:
// until its fingertips are 1 cm past the box, 9 - 3.5 + 1 = 6.5 cm.
TEST(OnlineReplanning, BacksOffPastTheObjectsBetweenTheFingersOnlyWhenAsked)
{
  for (double clear : {0.0, 0.15})
  {
    Scene scene;
    scene.robot = {0.0, -0.05, M_PI / 2, 0.12};
    scene.objects = {test::box("target", 0.0, 0.0), test::box("object_1", 0.0355, 0.0, 0.0, 0.03)};
    PlannerOptions o = plannerOptions();
    o.replan.many_iterations = o.feasibility.backoff_iterations = 0;
    o.replan.grasp_attempts = 2;
    o.replan.time_limit = 8.0;
    o.feasibility.backoff_clear_distance = clear;
    Rig s(scene, o);
    s.world.never_holds = true;
    std::vector<Control> controls;
    RunHooks hooks;
    hooks.on_step = [&](const Control& u, const WorldState&) { controls.push_back(u); };
    runOnlineReplanning(s.planner, s.world, 1, hooks);
    ASSERT_GE(s.world.closings, 1);
    // The re-opening, then the back-off straight back (the closing may have
    // turned the gripper a little), in one action.
    ASSERT_GE(controls.size(), 2u);
    ASSERT_GT(controls[0][kGripperOpening], 0.0);
    const Control& back = controls[1];
    EXPECT_LT(back[kRobotY], 0.0);
    EXPECT_EQ(back[kRobotRotation], 0.0);
    EXPECT_NEAR(back.head<2>().norm() * o.pbsto.control_duration, clear > 0.0 ? 0.065 : 0.05, 3e-3)
        << "clear " << clear;
  }
}

// feasibility.clear_before_target, both positions (test::boxBeforeTheTarget): a 3 cm box is between
// the fingers before the target (3 to 6 cm along them; the target 7 to 11).
// The plan is the straight line at 1 cm per action (no iterations, no
// approach paths), which pushes the box into the target. On: OR backs off
// after its first action, until the box is out of the fingers, and NR before
// its first plan. Off: neither ever moves straight back.
TEST(Replanning, BacksOffFromClutterBeforeTheTargetOnlyWhenAsked)
{
  for (Strategy strategy : {Strategy::kOnlineReplanning, Strategy::kNaiveReplanning})
    for (bool clear : {false, true})
    {
      const PlannerOptions o = straightLineOnly(clear, 6.0);
      Rig s(test::boxBeforeTheTarget(), o);
      ASSERT_TRUE(s.model->clutterBeforeObject(s.world.observe(), 0));
      std::vector<Control> controls;
      std::vector<WorldState> after;
      RunHooks hooks;
      hooks.on_step = [&](const Control& u, const WorldState& x)
      {
        controls.push_back(u);
        after.push_back(x);
      };
      const RunResult r = runStrategy(strategy, s.planner, s.world, 1, hooks);
      const std::string name = std::string(strategyName(strategy)) + (clear ? " on" : " off");
      ASSERT_GE(controls.size(), 2u) << name << ": " << r.message;
      ASSERT_EQ(r.replan_fresh.size(), r.replan_s.size()) << name;
      const bool planned_afresh = std::count(r.replan_fresh.begin(), r.replan_fresh.end(), true) > 0;
      if (!clear)
      {
        for (const Control& u : controls) EXPECT_FALSE(isBackOff(u, o)) << name;
        EXPECT_FALSE(planned_afresh) << name << ": no back-off, so no fresh plan after one";
        EXPECT_TRUE(r.back_offs.empty()) << name;
        continue;
      }
      // OR's plan after the back-off is a fresh one; NR's plans are all alike.
      EXPECT_EQ(planned_afresh, strategy == Strategy::kOnlineReplanning) << name;
      // OR sees the box after the plan's first action; NR before its first plan.
      const size_t first = strategy == Strategy::kOnlineReplanning ? 1 : 0;
      if (first == 1) EXPECT_GT(controls[0][kRobotY], 0.0) << name << ": the plan's first action";
      EXPECT_TRUE(isBackOff(controls[first], o)) << name;
      ASSERT_FALSE(r.back_offs.empty()) << name;
      EXPECT_EQ(r.back_offs.front().reason, BackOffReason::kClutter) << name;
      EXPECT_EQ(r.back_offs.front().at_action, static_cast<int>(first)) << name;
      EXPECT_FALSE(s.model->clutterBeforeObject(after[first], 0)) << name << ": the box is still in line";
    }
}

// PlannerConstants::kClearReach: the same box, now at the grasp point, with
// the target 3.5 cm past the fingertips, out of the 3 cm reach. After OR's
// first action (1 cm) it is within it, and the run backs off at once.
TEST(OnlineReplanning, BacksOffFromClutterBeforeATargetWithinReach)
{
  const double reach = PlannerConstants::kClearReach;
  PlannerOptions o = straightLineOnly(true, 6.0);
  Scene scene = test::boxBeforeTheTarget();
  scene.robot.y = -0.145;           // the 4 cm target 12.5 to 16.5 cm along the fingers (tips at 9)
  scene.objects[1].pose.y = -0.08;  // the box at the grasp point, 5 to 8 cm along
  Rig s(scene, o);
  ASSERT_FALSE(s.model->clutterBeforeObject(s.world.observe(), 0, reach)) << "the target starts within reach";
  ASSERT_TRUE(s.model->clutterBeforeObject(s.world.observe(), 0, reach + 0.01)) << "the box is not in line";
  std::vector<Control> controls;
  RunHooks hooks;
  hooks.on_step = [&](const Control& u, const WorldState&) { controls.push_back(u); };
  const RunResult r = runOnlineReplanning(s.planner, s.world, 1, hooks);
  ASSERT_GE(controls.size(), 2u) << r.message;
  EXPECT_GT(controls[0][kRobotY], 0.0) << "the plan's first action";
  EXPECT_TRUE(isBackOff(controls[1], o)) << "no back-off once the target came within reach";
}

// approach.avoid_failed_deg, both positions, OR and NR: in the same scene
// the straight line is the only sequence, so after the first back-off from
// the box every side on offer has failed. On, the run goes through the
// clutter: one back-off. Off, it backs off again and again.
TEST(Replanning, GoesThroughTheClutterOnceEverySideHasFailedOnlyWhenAsked)
{
  for (Strategy strategy : {Strategy::kOnlineReplanning, Strategy::kNaiveReplanning})
    for (bool avoid : {false, true})
    {
      PlannerOptions o = straightLineOnly(true, 12.0);
      o.approach.avoid_failed = avoid ? 20.0 * M_PI / 180.0 : 0.0;
      const BackOffCount c = countBackOffs(strategy, o);
      const std::string name = std::string(strategyName(strategy)) + (avoid ? " on" : " off");
      if (avoid)
      {
        EXPECT_EQ(c.backoffs, 1) << name << ": " << c.message;
        EXPECT_GE(c.actions, 4) << name << ": it went on after the back-off";
      }
      else
      {
        EXPECT_GE(c.backoffs, 2) << name << ": " << c.message;
      }
    }
}

}  // namespace
}  // namespace gic

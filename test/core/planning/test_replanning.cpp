#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "grasp_in_clutter/core/planning/execution_tracker.h"
#include "grasp_in_clutter/core/planning/replanning.h"
#include "grasp_in_clutter/core/scene/scene_file.h"
#include "grasp_in_clutter/core/study/sim_execution_world.h"
#include "test_helpers.h"

namespace gic
{
namespace
{

PlannerOptions plannerOptions()
{
  return test::shippedOptions(2);
}

Scene twoObjects()
{
  return loadSceneFile(std::string(GIC_SOURCE_DIR) + "/models/scenes/two_objects.yaml");
}

// The in-process world, counting the zero-velocity commands an executor gives.
// fail_after >= 0: the driver goes away after that many actions, whether an
// action runs whole (execute) or in parts (startAction, continueAction:
// replan.overlap); with fail_mid_action, during the
// fail_after-th action, after its first part.
class CountingWorld : public SimExecutionWorld
{
public:
  using SimExecutionWorld::SimExecutionWorld;
  void stop() override { ++stops; }
  bool execute(const Control& u, double duration, std::string& problem) override
  {
    if (failing(problem)) return false;
    ++executed;
    return SimExecutionWorld::execute(u, duration, problem);
  }
  bool startAction(const Control& u, double duration, double run_for, std::string& problem) override
  {
    if (failing(problem)) return false;
    ++executed;
    return SimExecutionWorld::startAction(u, duration, run_for, problem);
  }
  bool continueAction(double until, std::string& problem) override
  {
    if (fail_mid_action && failing(problem)) return false;
    return SimExecutionWorld::continueAction(until, problem);
  }
  bool failing(std::string& problem) const
  {
    if (fail_after < 0 || executed < fail_after) return false;
    problem = "the robot driver went away";
    return true;
  }
  bool fail_mid_action = false;
  bool closeGripper(int object, const Control& closing, double duration) override
  {
    before_closing = trueState();
    last_closing = closing;
    ++closings;
    if (jammed) return false;
    const bool held = SimExecutionWorld::closeGripper(object, closing, duration);
    return held && !never_holds;
  }
  int stops = 0, executed = 0, fail_after = -1, closings = 0;
  bool never_holds = false;  // a gripper that closes and holds nothing (slippery)
  bool jammed = false;       // a gripper that never moves (its command lost)
  WorldState before_closing;
  Control last_closing = Control::Zero();
};

struct Rig
{
  explicit Rig(const Scene& scene, PlannerOptions o = plannerOptions())
    : model(WorldModel::build(scene, test::worldOptions())),
      planner(model, o, model->targetIndex()),
      world(model, scene, 0.0, 1)
  {
  }
  std::shared_ptr<const WorldModel> model;
  Pbsto planner;
  CountingWorld world;
};

// replan.grasp_attempts: a gripper that never holds ends kNotHeld after that
// many closings, re-opening between them; both executors; the robot stopped.
TEST(Executors, NotHeldAfterTheGraspAttempts)
{
  for (Strategy strategy : {Strategy::kOnlineReplanning, Strategy::kNaiveReplanning})
    for (int attempts : {1, 2})
    {
      PlannerOptions o = plannerOptions();
      o.replan.grasp_attempts = attempts;
      Rig s(twoObjects(), o);
      s.world.never_holds = true;
      const RunResult r = runStrategy(strategy, s.planner, s.world, 1);
      EXPECT_EQ(r.outcome, Outcome::kNotHeld) << strategyName(strategy) << " " << attempts << ": " << r.message;
      EXPECT_EQ(s.world.closings, attempts) << strategyName(strategy);
      EXPECT_FALSE(r.grasped);
      EXPECT_NE(r.message.find("does not hold"), std::string::npos) << r.message;
      EXPECT_GE(s.world.stops, 1);
    }
}

// The NOT_HELD message gives the last closing's openings, so that a gripper
// that closed on nothing or let go can be told from one that never moved.
TEST(Executors, NotHeldNamesTheLastClosingsOpenings)
{
  for (bool jammed : {false, true})
  {
    PlannerOptions o = plannerOptions();
    o.replan.grasp_attempts = 1;
    Rig s(twoObjects(), o);
    s.world.never_holds = !jammed;
    s.world.jammed = jammed;
    const RunResult r = runOnlineReplanning(s.planner, s.world, 1);
    ASSERT_EQ(r.outcome, Outcome::kNotHeld) << r.message;
    const std::string from = "the last closing took the opening from ";
    const std::size_t at = r.message.find(from);
    ASSERT_NE(at, std::string::npos) << r.message;
    double before = 0.0, after = 0.0;
    ASSERT_EQ(std::sscanf(r.message.c_str() + at + from.size(), "%lf m to %lf m", &before, &after), 2) << r.message;
    EXPECT_NEAR(before, s.world.before_closing.robot[kGripperOpening], 1e-3) << r.message;
    if (jammed)
      EXPECT_NEAR(after, before, 1e-3) << r.message;
    else
      EXPECT_LT(after, before - 0.01) << r.message;
  }
}

// execution_cost is Eq. (2) over the executed controls: their running
// terms, then c_g at the last state they reached, where the gripper began
// the closing the run ends in (held, or not held), not where the closing
// left the target.
TEST(Executors, ExecutionCostIsEq2OverTheExecutedControls)
{
  for (Strategy strategy : {Strategy::kOnlineReplanning, Strategy::kNaiveReplanning})
    for (bool holds : {true, false})
    {
      PlannerOptions o = plannerOptions();
      o.replan.grasp_attempts = 1;  // one closing, at the end
      Rig s(twoObjects(), o);
      s.world.never_holds = !holds;
      WorldState x = s.world.observe();
      Control previous = Control::Zero();
      double expected = 0.0;
      RunHooks hooks;
      hooks.on_step = [&](const Control& u, const WorldState& next)
      {
        expected += s.planner.cost().step(previous, u, x, next);
        previous = u;
        x = next;
      };
      const RunResult r = runStrategy(strategy, s.planner, s.world, 1, hooks);
      const std::string name = std::string(strategyName(strategy)) + (holds ? " held" : " not held");
      ASSERT_EQ(r.outcome, holds ? Outcome::kSucceeded : Outcome::kNotHeld) << name << ": " << r.message;
      EXPECT_EQ(x.robot, s.world.before_closing.robot) << name << ": the last action ends where the closing begins";
      expected += s.planner.cost().terminal(x);
      const double after_closing = s.planner.cost().terminal(s.world.observe());
      ASSERT_GT(std::abs(after_closing - s.planner.cost().terminal(x)), 1e-6) << name << ": the closing moved nothing";
      EXPECT_NEAR(r.execution_cost, expected, 1e-9 * expected) << name;
    }
}

TEST(OnlineReplanning, GraspsTheTargetWithoutUncertainty)
{
  Rig s(twoObjects());
  std::vector<Progress> progress;
  RunHooks hooks;
  hooks.on_progress = [&](const Progress& p) { progress.push_back(p); };
  const RunResult r = runOnlineReplanning(s.planner, s.world, 1, hooks);
  EXPECT_EQ(r.outcome, Outcome::kSucceeded) << r.message;
  EXPECT_TRUE(r.grasped) << r.message;
  EXPECT_TRUE(r.dropped.empty());
  EXPECT_GT(r.executed_actions, 0);
  EXPECT_GT(r.initial_plan_s, 0.0);
  EXPECT_TRUE(s.model->inPregrasp(s.world.trueState(), 0) || r.grasped);
  EXPECT_GE(s.world.stops, 1);  // the robot is stopped at the end
  ASSERT_FALSE(progress.empty());
  EXPECT_EQ(progress.front().phase, Phase::kPlanning);
  EXPECT_EQ(progress.back().phase, Phase::kGrasping);
}

TEST(NaiveReplanning, PlansAgainUntilTheTargetIsReached)
{
  // Two 1 s actions at 0.04 m/s cover 8 of the 24 cm to the target, and with
  // no optimisation (ManyIter = 0) every plan ends short: NR must loop.
  PlannerOptions o = plannerOptions();
  o.replan.many_iterations = 0;
  o.replan.initial_actions = 2;
  o.approach.angles.clear();  // straight lines only: an approach path would reach the target at once
  Scene scene = twoObjects();
  scene.objects[1].pose = {0.2, 0.2, 0.0};  // out of the way
  Rig s(scene, o);
  const RunResult r = runNaiveReplanning(s.planner, s.world, 1);
  EXPECT_EQ(r.outcome, Outcome::kSucceeded) << r.message;
  EXPECT_GE(r.replans, 2);
  EXPECT_EQ(r.executed_actions % 2, 0);  // whole plans, open loop
  EXPECT_GE(s.world.stops, 1);
}

TEST(Executors, StopTheRobotOnEveryWayOut)
{
  for (Strategy strategy : {Strategy::kOnlineReplanning, Strategy::kNaiveReplanning})
  {  // a stop request before the first action
    {
      Rig s(twoObjects());
      RunHooks hooks;
      hooks.stop_requested = [] { return true; };
      const RunResult r = runStrategy(strategy, s.planner, s.world, 1, hooks);
      EXPECT_EQ(r.outcome, Outcome::kStopped);
      EXPECT_EQ(s.world.executed, 0);
      EXPECT_GE(s.world.stops, 1);
    }  // the execution world fails after one action
    {
      Rig s(twoObjects());
      s.world.fail_after = 1;
      const RunResult r = runStrategy(strategy, s.planner, s.world, 1);
      EXPECT_EQ(r.outcome, Outcome::kError);
      EXPECT_NE(r.message.find("driver went away"), std::string::npos) << r.message;
      EXPECT_GE(s.world.stops, 1);
    }
    // OR with its actions run in parts (overlapped): the world fails after
    // one action, and in the middle of the first.
    for (bool mid_action : {false, true})
    {
      if (strategy != Strategy::kOnlineReplanning) break;
      PlannerOptions o = plannerOptions();
      o.replan.overlap = true;
      Rig s(twoObjects(), o);
      s.world.fail_after = 1;
      s.world.fail_mid_action = mid_action;
      const RunResult r = runStrategy(strategy, s.planner, s.world, 1);
      EXPECT_EQ(r.outcome, Outcome::kError) << (mid_action ? "mid-action" : "after one");
      EXPECT_NE(r.message.find("driver went away"), std::string::npos) << r.message;
      EXPECT_EQ(s.world.executed, 1);
      EXPECT_EQ(r.executed_actions, mid_action ? 0 : 1);
      EXPECT_GE(s.world.stops, 1);
    }  // a time limit shorter than the way to the target
    {
      PlannerOptions o = plannerOptions();
      o.replan.time_limit = 0.5;
      Rig s(twoObjects(), o);
      const RunResult r = runStrategy(strategy, s.planner, s.world, 1);
      EXPECT_EQ(r.outcome, Outcome::kTimedOut) << strategyName(strategy);
      EXPECT_NE(r.message.find("0.5 s"), std::string::npos) << r.message;
      EXPECT_LE(r.executed_actions, 1);
      EXPECT_GE(s.world.stops, 1);
    }
  }
}

TEST(Executors, ReportADroppedObject)
{
  // A box at the far edge straight behind the target: pushing through drops it.
  Scene scene;
  scene.robot = {0.0, 0.12, M_PI / 2, 0.02};  // almost closed: the target is pushed, not grasped
  scene.objects = {test::box("target", 0.0, 0.22), test::box("object_1", -0.2, -0.2)};
  PlannerOptions o = plannerOptions();
  o.replan.many_iterations = 0;
  o.replan.initial_speed = 0.1;
  o.feasibility.reject_unsafe = false;  // the paper's PBSTO executes what it planned
  o.approach.angles.clear();            // straight through the target, nothing else
  {
    Rig s(scene, o);
    const RunResult r = runNaiveReplanning(s.planner, s.world, 1);
    EXPECT_EQ(r.outcome, Outcome::kObjectDropped) << r.message;
    EXPECT_EQ(r.dropped, std::vector<std::string>{"target"});
    EXPECT_NE(r.message.find("target"), std::string::npos);
    EXPECT_GE(s.world.stops, 1);
  }
  // With the lever on, the plan that drops the target is never executed:
  // the robot backs off instead, and the run times out with nothing dropped.
  o.feasibility.reject_unsafe = true;
  o.replan.time_limit = 10.0;
  for (Strategy strategy : {Strategy::kNaiveReplanning, Strategy::kOnlineReplanning})
  {
    Rig s(scene, o);
    const RunResult r = runStrategy(strategy, s.planner, s.world, 1);
    EXPECT_NE(r.outcome, Outcome::kObjectDropped) << strategyName(strategy) << ": " << r.message;
    EXPECT_TRUE(r.dropped.empty()) << strategyName(strategy);
    EXPECT_GE(r.executed_actions, 1) << strategyName(strategy);  // it backed off
  }
}

// twoObjects with a straight line too slow to reach the goal (0.2 cm per
// action), no iterations, no approach paths and no stuck rule: OR re-plans
// after every action, from its candidates alone.
PlannerOptions slowLineOnly(double time_limit)
{
  PlannerOptions o = plannerOptions();
  o.replan.initial_speed = 0.002;
  o.replan.many_iterations = o.replan.few_iterations = o.feasibility.backoff_iterations = 0;
  o.replan.time_limit = time_limit;
  o.feasibility.stuck_replans = 0;
  o.approach.angles.clear();  // an approach path of 175 slow actions would reach the goal
  return o;
}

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

// replan.fresh_line, both positions: with no iterations and no samples a
// re-plan rolls out its candidates only, the warm start (line 11) and, when
// asked, a fresh straight line from the observed state beside it. The
// speed is too low to reach the goal, so OR re-plans after every action.
TEST(OnlineReplanning, RollsOutAFreshStraightLineBesideTheWarmStartOnlyWhenAsked)
{
  for (bool fresh : {false, true})
  {
    PlannerOptions o = slowLineOnly(6.0);
    o.replan.fresh_line = fresh;
    Rig s(twoObjects(), o);
    const RunResult r = runOnlineReplanning(s.planner, s.world, 1, {});
    ASSERT_GE(r.replans, 3) << r.message;
    for (int rollouts : r.replan_rollouts) EXPECT_EQ(rollouts, fresh ? 2 : 1);
  }
}

// A planned stand short of the goal is never executed. The planner's target
// is 2 cm in radius, the real one 8 cm: the straight line (no iterations, no
// samples) arrives in four actions and stands for the rest, predicted to
// have the target between the fingers, while in the world the fingertips
// push it ahead. OR re-plans instead of standing (blocking and overlapped).
TEST(OnlineReplanning, NeverStandsShortOfTheGoal)
{
  for (bool overlap : {false, true})
  {
    Scene truth = twoObjects();
    truth.objects.resize(1);  // the target alone
    Scene planning = truth;
    planning.objects[0].radius = 0.02;
    truth.objects[0].radius = 0.08;
    PlannerOptions o = plannerOptions();
    o.replan.many_iterations = o.replan.few_iterations = o.feasibility.backoff_iterations = 0;
    o.replan.initial_actions = 10;
    o.replan.initial_speed = 0.1;
    o.replan.time_limit = 16.0;
    o.replan.overlap = overlap;
    o.approach.angles.clear();
    const auto planning_model = WorldModel::build(planning, test::worldOptions());
    const auto true_model = WorldModel::build(truth, test::worldOptions());
    Pbsto planner(planning_model, o, 0);
    CountingWorld world(true_model, planning, 0.0, 1);
    int stands = 0, actions = 0;
    RunHooks hooks;
    hooks.on_step = [&](const Control& u, const WorldState&)
    {
      ++actions;
      stands += u.isZero();
    };
    const RunResult r = runOnlineReplanning(planner, world, 1, hooks);
    EXPECT_GE(r.replans, 1) << r.message;
    EXPECT_GE(actions, 6) << r.message;
    EXPECT_EQ(world.closings, 0) << "the target reached the fingers: the test shows nothing";
    EXPECT_EQ(stands, 0) << "of " << actions << " actions, overlap " << overlap;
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
// Every plan the straight line at 1 cm per action; no other back-off.
PlannerOptions straightLineOnly(bool clear_before_target, double time_limit)
{
  PlannerOptions o = plannerOptions();
  o.replan.many_iterations = o.replan.few_iterations = o.feasibility.backoff_iterations = 0;
  o.replan.initial_speed = 0.01;
  o.replan.time_limit = time_limit;
  o.feasibility.stuck_replans = 0;
  o.feasibility.clear_before_target = clear_before_target;
  o.approach.angles.clear();
  o.approach.avoid_failed = 0.0;  // the straight line may be tried again
  return o;
}

// Straight back along the scene's heading (+y), at least about backoff_distance.
bool isBackOff(const Control& u, const PlannerOptions& o)
{
  return u[kRobotY] < -0.9 * o.feasibility.backoff_distance && u[kRobotRotation] == 0.0;
}

std::function<bool(const Control&)> isBackOffFn(const PlannerOptions& o)
{
  return [o](const Control& u) { return isBackOff(u, o); };
}

// A run of `strategy` from boxBeforeTheTarget: its straight back-offs, its actions, its message.
struct BackOffCount
{
  int backoffs = 0, actions = 0;
  std::string message;
};
BackOffCount countBackOffs(Strategy strategy, const PlannerOptions& o)
{
  Rig s(test::boxBeforeTheTarget(), o);
  BackOffCount c;
  RunHooks hooks;
  hooks.on_step = [&](const Control& u, const WorldState&)
  {
    c.backoffs += isBackOff(u, o);
    ++c.actions;
  };
  c.message = runStrategy(strategy, s.planner, s.world, 1, hooks).message;
  return c;
}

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

// An overlapped action runs in three parts (to the window, to the lead
// point, to the end). On its own grid of physics steps they add up to the
// action run whole, and actionTime() says when each observation was taken;
// rounded part by part, 0.65 + 0.05 + 0.3 s were 32 + 2 + 15 = 49 steps.
TEST(SimExecutionWorld, AnActionInPartsRunsTheWholeActionsSteps)
{
  Rig whole(twoObjects()), parts(twoObjects());
  const Control u(0.0, 0.05, 0.1, 0.0);
  std::string problem;
  ASSERT_TRUE(whole.world.execute(u, 1.0, problem)) << problem;
  const double dt = parts.model->model()->opt.timestep;
  ASSERT_TRUE(parts.world.startAction(u, 1.0, 0.65, problem)) << problem;
  EXPECT_NEAR(parts.world.actionTime(), parts.model->stepsFor(0.65) * dt, 1e-12);
  ASSERT_TRUE(parts.world.continueAction(0.7, problem)) << problem;
  EXPECT_NEAR(parts.world.actionTime(), 0.7, 1e-12);
  ASSERT_TRUE(parts.world.continueAction(1.0, problem)) << problem;
  EXPECT_NEAR(parts.world.actionTime(), 1.0, 1e-12);
  const WorldState a = whole.world.trueState(), b = parts.world.trueState();
  EXPECT_LT((a.robot - b.robot).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT((a.robot - whole.model->initialState().robot).head<2>().norm(), 0.04) << "the robot moved";
}

// replan.overlap at no uncertainty: the planning world is the execution
// world, so the state predicted at the lead point (from the observed poses
// and their velocities over the last 50 ms) is the one observed at the
// action's end, up to the finite differences, and the re-plan made from it
// is the blocking run's. The overlapped run executes the blocking run's
// controls, none of its re-plans is late, and they are not charged. "The
// same" is within 1 mm/s: this run's plan pushes at 0.23 m/s in the action
// before its last re-plan, the finite-difference velocities do not carry
// all of that push into the prediction, and the re-plan from it differs by
// 0.28 mm/s. Both runs plan from rest, so that the re-plans differ only in
// where they start.
TEST(OnlineReplanning, OverlappedRunExecutesTheBlockingRunsControls)
{
  std::vector<std::vector<Control>> executed(2);
  std::vector<RunResult> results;
  for (bool overlap : {false, true})
  {
    PlannerOptions o = plannerOptions();
    o.replan.overlap = overlap;
    Rig s(twoObjects(), o);
    RunHooks hooks;
    hooks.on_step = [&](const Control& u, const WorldState&) { executed[overlap].push_back(u); };
    results.push_back(runOnlineReplanning(s.planner, s.world, 1, hooks));
  }
  const RunResult &blocking = results[0], &overlapped = results[1];
  ASSERT_EQ(blocking.outcome, Outcome::kSucceeded) << blocking.message;
  EXPECT_EQ(overlapped.outcome, Outcome::kSucceeded) << overlapped.message;
  ASSERT_EQ(executed[0].size(), executed[1].size());
  for (size_t t = 0; t < executed[0].size(); ++t)
    EXPECT_LT((executed[0][t] - executed[1][t]).cwiseAbs().maxCoeff(), 1e-3) << "action " << t;
  EXPECT_EQ(overlapped.late_replans, 0);
  EXPECT_EQ(blocking.late_replans, 0);
  EXPECT_LT(overlapped.planning_charged_s, blocking.planning_charged_s);
}

// A re-plan that does not fit in the lead (charged 2.4 ms per rollout
// action: a lead of 10 ms fits 4) is late: it is counted, and the plan in
// force goes on, so the run executes the initial plan's controls while they
// last. With the paper's blocking re-plans nothing is ever late.
TEST(OnlineReplanning, AReplanLongerThanTheLeadIsLateAndTheOldPlanRunsOn)
{
  PlannerOptions o = plannerOptions();
  o.replan.overlap = true;
  o.replan.overlap_lead = 0.01;
  o.replan.overlap_lead_factor = 0.0;  // a fixed lead
  o.replan.charge_per_rollout_action = 0.0024;
  Rig s(twoObjects(), o);
  std::vector<Trajectory> plans;    // the plans taken (on_plan is not called for a late one)
  std::vector<size_t> taken_after;  // actions executed when each was taken
  std::vector<Control> executed;
  RunHooks hooks;
  hooks.on_plan = [&](const Trajectory& t)
  {
    plans.push_back(t);
    taken_after.push_back(executed.size());
  };
  hooks.on_step = [&](const Control& u, const WorldState&) { executed.push_back(u); };
  const RunResult r = runOnlineReplanning(s.planner, s.world, 1, hooks);
  ASSERT_FALSE(plans.empty());
  EXPECT_GE(r.late_replans, 1) << r.message;
  EXPECT_EQ(static_cast<int>(plans.size()), 1 + r.replans - r.late_replans);
  // Until the next plan was taken, the initial plan's controls ran in order.
  const size_t until = std::min(plans.size() > 1 ? taken_after[1] : executed.size(), plans[0].controls.size());
  EXPECT_GE(until, 2u);
  for (size_t t = 0; t < until; ++t) EXPECT_EQ(executed[t], plans[0].controls[t]) << "action " << t;
}

// replan.overlap, a back-off (test::boxBeforeTheTarget): the fresh plan
// after it is made while it runs. The world records whether an action is
// under way when each plan arrives.
class ActionWatchingWorld : public CountingWorld
{
public:
  using CountingWorld::CountingWorld;
  bool startAction(const Control& u, double duration, double run_for, std::string& problem) override
  {
    current = u, under_way = true, action_duration = duration;
    return CountingWorld::startAction(u, duration, run_for, problem);
  }
  bool continueAction(double until, std::string& problem) override
  {
    if (until >= action_duration) under_way = false;
    return CountingWorld::continueAction(until, problem);
  }
  Control current = Control::Zero();
  bool under_way = false;
  double action_duration = 0.0;
};

struct BackOffRun
{
  RunResult result;
  std::vector<Control> executed;
  int plans_during_back_off = 0, fresh_plans = 0;
};

BackOffRun runBackingOff(const PlannerOptions& o)
{
  const Scene scene = test::boxBeforeTheTarget();
  const auto model = WorldModel::build(scene, test::worldOptions());
  Pbsto planner(model, o, model->targetIndex());
  ActionWatchingWorld world(model, scene, 0.0, 1);
  BackOffRun run;
  RunHooks hooks;
  hooks.on_step = [&](const Control& u, const WorldState&) { run.executed.push_back(u); };
  hooks.on_plan = [&](const Trajectory&)
  { run.plans_during_back_off += world.under_way && isBackOff(world.current, o); };
  run.result = runOnlineReplanning(planner, world, 1, hooks);
  run.fresh_plans = static_cast<int>(std::count(run.result.replan_fresh.begin(), run.result.replan_fresh.end(), true));
  return run;
}

bool baseStands(const Control& u)
{
  return u[kRobotX] == 0.0 && u[kRobotY] == 0.0 && u[kRobotRotation] == 0.0;
}

TEST(OnlineReplanning, ABackOffsFreshPlanIsMadeWhileItRuns)
{
  PlannerOptions o = straightLineOnly(true, 20.0);
  o.replan.overlap = true;
  const BackOffRun run = runBackingOff(o);
  ASSERT_GE(run.fresh_plans, 1) << run.result.message;
  EXPECT_EQ(run.plans_during_back_off, run.fresh_plans) << "every fresh plan arrives while its back-off runs";
  EXPECT_EQ(run.result.late_replans, 0);
  EXPECT_EQ(std::count_if(run.executed.begin(), run.executed.end(), isBackOffFn(o)), run.fresh_plans);
  for (size_t t = 0; t < run.executed.size(); ++t)
    EXPECT_FALSE(baseStands(run.executed[t])) << "action " << t << " of " << run.result.message;
  // Blocking, the same run waits for its fresh plans after the back-off.
  o.replan.overlap = false;
  EXPECT_EQ(runBackingOff(o).plans_during_back_off, 0);
}

// A fresh plan that is late for the back-off's end (every rollout action
// charged 1 s, so that every plan is late and the run times out): the
// robot goes on backing off slowly, for as long as the plan is late, and
// then takes it; it never stands.
TEST(OnlineReplanning, ALateFreshPlanKeepsTheRobotBackingOffSlowly)
{
  PlannerOptions o = straightLineOnly(true, 60.0);
  o.replan.overlap = true;
  o.replan.charge_per_rollout_action = 1.0;
  const BackOffRun run = runBackingOff(o);
  ASSERT_GE(run.fresh_plans, 1) << run.result.message;
  EXPECT_GE(run.result.late_replans, run.fresh_plans);
  const double slow = PlannerConstants::kBackoffFollowSpeed;
  const auto creeping = [&](const Control& u)
  { return std::abs(u[kRobotY] + slow) < 1e-12 && std::abs(u[kRobotX]) < 1e-12 && u[kRobotRotation] == 0.0; };
  EXPECT_GE(std::count_if(run.executed.begin(), run.executed.end(), creeping), run.fresh_plans);

  for (size_t t = 0; t < run.executed.size(); ++t)
    EXPECT_FALSE(baseStands(run.executed[t])) << "action " << t << " of " << run.result.message;
}

// feasibility.backoff_plan_overrun_max: a fresh plan more than this late
// for the back-off's end stops iterating and is taken with the iterations it
// has (every rollout action charged 1 s, so that one batch is already far
// past the limit); without the limit it runs all of backoff_iterations
// (nothing reaches the goal, so that none stops early).
TEST(OnlineReplanning, AFreshPlanPastTheOverrunLimitStopsIterating)
{
  PlannerOptions o = straightLineOnly(true, 60.0);
  o.replan.overlap = true;
  o.replan.charge_per_rollout_action = 1.0;
  o.feasibility.backoff_iterations = 3;
  o.pbsto.cost_threshold = -1.0;
  const auto freshRollouts = [](const RunResult& r)
  {
    std::vector<int> rollouts;
    for (size_t i = 0; i < r.replan_fresh.size(); ++i)
      if (r.replan_fresh[i]) rollouts.push_back(r.replan_rollouts[i]);
    return rollouts;
  };
  const int one_batch = o.pbsto.samples + 1 + 1;  // the samples, line 1's sequence, the weighted mean
  o.feasibility.backoff_plan_overrun_max = 1.0;
  const std::vector<int> limited = freshRollouts(runBackingOff(o).result);
  ASSERT_FALSE(limited.empty());
  for (int n : limited) EXPECT_LE(n, one_batch);
  o.feasibility.backoff_plan_overrun_max = 0.0;
  const std::vector<int> unlimited = freshRollouts(runBackingOff(o).result);
  ASSERT_FALSE(unlimited.empty());
  EXPECT_GT(*std::max_element(unlimited.begin(), unlimited.end()), one_batch);
}

// PlannerConstants::kOverlapVelocityWindow: the prediction from the lead point starts
// with the velocities of the poses' change over the window. A box observed
// 2.5 cm further on than 50 ms before slides on (0.5 m/s against friction
// 0.4: about 3 cm); predicted from rest it stays where it was seen.
// (This was a whole run of two_objects, where the gripper knocked the box;
// since the fingers hold their opening, nothing there slides at a lead point.)
TEST(OnlineReplanning, ThePredictionCarriesTheObservedVelocities)
{
  Scene scene;
  scene.objects = {test::cylinder("target", 0.2, 0.2), test::box("object_1", 0.0, 0.0)};
  const auto model = WorldModel::build(scene, test::worldOptions());
  Pbsto planner(model, plannerOptions(), 0);
  const WorldState x = model->initialState();
  WorldState earlier = x;
  earlier.objects[1].position.x() -= 0.025;
  const double from_rest = planner.predict(x, x, 0.0, Control::Zero(), 0.3).objects[1].position.x();
  const double sliding = planner.predict(earlier, x, 0.05, Control::Zero(), 0.3).objects[1].position.x();
  EXPECT_NEAR(from_rest, 0.0, 1e-3);
  EXPECT_GT(sliding, 0.02);
  EXPECT_LT(sliding, 0.05);
}

}  // namespace
}  // namespace gic

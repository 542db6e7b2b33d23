// The executors' contract (replanning.h): OR and NR grasp, end NOT_HELD
// after their attempts, account Eq. 2 over what ran, report drops and stop
// the robot on every way out; OR's line-12 additions.
#include "replanning_fixtures.h"

namespace gic
{
namespace
{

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

}  // namespace
}  // namespace gic

// Overlapped re-planning (replan.overlap): each action re-planned while it
// runs, late re-plans, back-offs planned afresh while they run.
#include "grasp_in_clutter/core/planning/action_predictor.h"
#include "replanning_fixtures.h"

namespace gic
{
namespace
{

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
  ActionPredictor predictor(model, plannerOptions().pbsto.freeze_margin);
  const WorldState x = model->initialState();
  WorldState earlier = x;
  earlier.objects[1].position.x() -= 0.025;
  const double from_rest = predictor.predict(x, x, 0.0, Control::Zero(), 0.3).objects[1].position.x();
  const double sliding = predictor.predict(earlier, x, 0.05, Control::Zero(), 0.3).objects[1].position.x();
  EXPECT_NEAR(from_rest, 0.0, 1e-3);
  EXPECT_GT(sliding, 0.02);
  EXPECT_LT(sliding, 0.05);
}

}  // namespace
}  // namespace gic

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "grasp_in_clutter/core/base/robot_config.h"
#include "grasp_in_clutter/core/planning/pbsto.h"
#include "grasp_in_clutter/core/planning/straight_line.h"
#include "grasp_in_clutter/core/scene/random_scene.h"
#include "grasp_in_clutter/core/scene/uncertainty.h"
#include "test_helpers.h"

namespace gic
{
namespace
{

PlannerOptions plannerOptions(int threads)
{
  return test::shippedOptions(threads);
}

// The target off to the side; the initial controls go straight ahead, so
// the straight line ends far from it and there is cost to remove.
struct OffsetScene
{
  OffsetScene()
  {
    Scene s;
    s.objects = {test::cylinder("target", 0.08, 0.02), test::box("object_1", -0.15, 0.15)};
    model = WorldModel::build(s, test::worldOptions());
    x0 = model->initialState();
    controls.assign(6, Control(0.0, 0.04, 0.0, 0.0));
  }
  std::shared_ptr<const WorldModel> model;
  WorldState x0;
  std::vector<Control> controls;
};

TEST(Pbsto, LowersTheCostAndNeverRaisesIt)
{
  OffsetScene scene;
  Pbsto planner(scene.model, plannerOptions(2), 0);
  const PbstoResult none = planner.optimize(scene.x0, scene.controls, 0, 1);
  const PbstoResult some = planner.optimize(scene.x0, scene.controls, 20, 1);
  EXPECT_EQ(none.iterations, 0);
  EXPECT_GT(some.iterations, 0);
  EXPECT_LT(some.plan.cost, 0.5 * none.plan.cost);
  // The cost each iteration keeps is never above the one before (lines
  // 10-13). Lines 8-9 return a sample that reaches the goal whatever it
  // costs, so the goal is put out of reach here.
  PlannerOptions unreachable = plannerOptions(2);
  unreachable.pbsto.cost_threshold = -1.0;
  Pbsto never_at_goal(scene.model, unreachable, 0);
  double previous = never_at_goal.optimize(scene.x0, scene.controls, 0, 1).plan.cost;
  EXPECT_EQ(previous, none.plan.cost);
  for (int iterations = 1; iterations <= 4; ++iterations)
  {
    const PbstoResult r = never_at_goal.optimize(scene.x0, scene.controls, iterations, 7);
    EXPECT_FALSE(r.cut_short);
    EXPECT_LE(r.plan.cost, previous) << iterations;
    previous = r.plan.cost;
  }
}

TEST(Pbsto, PredictedStatesMatchAReplayOfTheControls)
{
  OffsetScene scene;
  Pbsto planner(scene.model, plannerOptions(2), 0);
  const PbstoResult r = planner.optimize(scene.x0, scene.controls, 5, 3);
  ASSERT_EQ(r.plan.states.size(), r.plan.controls.size() + 1);
  // Bit for bit in a world that freezes as a planner's worker does
  // (pbsto.freeze_margin), and to a tenth of a millimetre in the full model.
  World frozen(scene.model), full(scene.model);
  frozen.enableFreezing(planner.options().pbsto.freeze_margin);
  frozen.setState(scene.x0);
  frozen.freezeOutOfReach();
  full.setState(scene.x0);
  for (const Control& u : r.plan.controls)
  {
    ASSERT_TRUE(frozen.step(u, 1.0).ok);
    ASSERT_TRUE(full.step(u, 1.0).ok);
  }
  EXPECT_EQ(frozen.state().robot, r.plan.states.back().robot);
  EXPECT_EQ(frozen.state().objects[0].position, r.plan.states.back().objects[0].position);
  EXPECT_LT((full.state().robot - r.plan.states.back().robot).norm(), 1e-4);
  EXPECT_LT((full.state().objects[0].position - r.plan.states.back().objects[0].position).norm(), 1e-4);
}

TEST(Pbsto, SameResultForAnyNumberOfThreads)
{
  // Paper scene 2, aimed off to the side so that the iterations have work.
  const auto model = WorldModel::build(makeRandomScene(2), test::worldOptions());
  const WorldState x0 = model->initialState();
  const std::vector<Control> controls(6, Control(0.02, 0.04, 0.0, 0.0));
  Pbsto one(model, plannerOptions(1), 0), two(model, plannerOptions(2), 0), three(model, plannerOptions(3), 0);
  const PbstoResult a = one.optimize(x0, controls, 4, 11);
  const PbstoResult b = two.optimize(x0, controls, 4, 11);
  const PbstoResult c = three.optimize(x0, controls, 4, 11);
  ASSERT_GT(a.iterations, 0);
  EXPECT_EQ(one.threads(), 1);
  EXPECT_EQ(two.threads(), 2);
  ASSERT_NO_FATAL_FAILURE(test::expectSamePlan(a, b));
  ASSERT_NO_FATAL_FAILURE(test::expectSamePlan(a, c));
  // And another seed explores differently.
  EXPECT_NE(one.optimize(x0, controls, 4, 12).plan.cost, a.plan.cost);
}

TEST(Pbsto, AnInterruptEndsTheIterationsEarly)
{
  OffsetScene scene;
  PlannerOptions o = plannerOptions(2);
  o.pbsto.cost_threshold = -1.0;  // nothing reaches the goal: all 50 iterations would run
  Pbsto planner(scene.model, o, 0);
  int polls = 0;
  planner.setInterrupt([&] { return ++polls >= 3; });
  const PbstoResult r = planner.optimize(scene.x0, scene.controls, 50, 1);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.iterations, 3);
  planner.setInterrupt(nullptr);
  EXPECT_EQ(planner.optimize(scene.x0, scene.controls, 5, 1).iterations, 5);
}

// Ours (Pbsto::Enough): polled between iterations with the result so far,
// whose work grows; true ends the optimisation there, as the interrupt does.
TEST(Pbsto, EnoughEndsTheIterationsWithTheWorkSoFar)
{
  OffsetScene scene;
  PlannerOptions o = plannerOptions(2);
  o.pbsto.cost_threshold = -1.0;  // nothing reaches the goal: all 50 iterations would run
  Pbsto planner(scene.model, o, 0);
  std::vector<int> work;
  const PbstoResult r = planner.optimize(scene.x0, scene.controls, 50, 1, {},
                                         [&](const PbstoResult& so_far)
                                         {
                                           work.push_back(so_far.rollout_actions);
                                           return work.size() >= 2;
                                         });
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.iterations, 2);
  ASSERT_EQ(work.size(), 2u);
  EXPECT_GT(work[0], 0);
  EXPECT_GT(work[1], work[0]);
  EXPECT_EQ(r.rollout_actions, work[1]);
}

TEST(Pbsto, StopsAtTheGoalAndCutsTheSequenceShort)
{
  // The target 10 cm ahead of the grasp point: two 0.05 m/s actions reach it,
  // so ten straight actions are cut short once the goal is reached.
  Scene s;
  s.robot = {0.0, -0.15, M_PI / 2, 0.12};
  s.objects = {test::cylinder("target", 0.0, 0.0), test::box("object_1", 0.2, 0.2)};
  const auto model = WorldModel::build(s, test::worldOptions());
  Pbsto planner(model, plannerOptions(2), 0);
  const WorldState x0 = model->initialState();
  std::vector<Control> controls(10, Control(0.0, 0.05, 0.0, 0.0));
  const PbstoResult nominal = planner.optimize(x0, controls, 0, 1);
  EXPECT_FALSE(planner.reachesGoal(nominal.plan));  // ten actions overshoot by 40 cm
  const PbstoResult r = planner.optimize(x0, controls, 50, 1);
  EXPECT_TRUE(r.below_threshold);
  EXPECT_TRUE(r.cut_short);
  EXPECT_LT(r.plan.controls.size(), controls.size());
  EXPECT_GE(static_cast<int>(r.plan.controls.size()), planner.options().pbsto.min_steps);
  EXPECT_TRUE(model->inPregrasp(r.plan.states.back(), 0));
}

// A rollout whose physics breaks (here: a non-finite control at step 2, which
// World::step refuses) keeps what came before, costs +inf and is unstable,
// so lines 10-13 never choose it.
TEST(Pbsto, ABrokenRolloutIsDiscarded)
{
  OffsetScene scene;
  Pbsto planner(scene.model, plannerOptions(1), 0);
  World world(scene.model);
  world.setState(scene.x0);
  const Snapshot start = world.snapshot();
  Trajectory t;
  t.controls = scene.controls;
  t.controls[2][kRobotX] = std::nan("");
  EXPECT_FALSE(planner.rollout(world, start, t, false));
  EXPECT_FALSE(t.stable);
  EXPECT_TRUE(std::isinf(t.cost));
  EXPECT_EQ(t.controls.size(), 2u);
  EXPECT_EQ(t.states.size(), 3u);
  EXPECT_NE(t.problem.find("not finite"), std::string::npos) << t.problem;
  // As the initial sequence: the first iteration's samples inherit the NaN
  // and break too; none is chosen, and the optimiser goes on from the part
  // of the sequence that worked, so the result is stable and finite.
  std::vector<Control> broken = scene.controls;
  broken[2][kRobotX] = std::nan("");
  const PbstoResult b = planner.optimize(scene.x0, broken, 3, 1);
  EXPECT_TRUE(b.plan.stable);
  EXPECT_TRUE(std::isfinite(b.plan.cost));
  EXPECT_EQ(b.plan.controls.size(), 2u);
  for (const Control& u : b.plan.controls) EXPECT_TRUE(u.allFinite());
  EXPECT_GT(b.unstable_rollouts, 0);
}

// Line 5's noise (ours, Pbsto::addNoise): each sample turns by one offset
// over its whole sequence, while its translation is perturbed action by
// action, so that a sample's turn rate never jumps between its actions.
TEST(Pbsto, ASampleTurnsByOneOffsetAndTranslatesByActionNoise)
{
  OffsetScene scene;
  PlannerOptions o = plannerOptions(1);
  o.pbsto.cost_threshold = -1.0;  // nothing is cut short
  Pbsto planner(scene.model, o, 0);
  int changed = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed)
  {
    const PbstoResult r = planner.optimize(scene.x0, scene.controls, 1, seed);
    ASSERT_EQ(r.plan.controls.size(), scene.controls.size());
    const Control first = r.plan.controls[0] - scene.controls[0];
    if (first.head<3>().norm() == 0.0) continue;  // line 1's sequence stayed
    ++changed;
    double turn_spread = 0.0, translation_spread = 0.0;
    for (size_t t = 1; t < r.plan.controls.size(); ++t)
    {
      const Control d = r.plan.controls[t] - scene.controls[t];
      turn_spread = std::max(turn_spread, std::abs(d[kRobotRotation] - first[kRobotRotation]));
      translation_spread = std::max(translation_spread, (d.head<2>() - first.head<2>()).norm());
    }
    EXPECT_LT(turn_spread, 1e-12) << seed;
    EXPECT_GT(translation_spread, 1e-3) << seed;
  }
  EXPECT_GT(changed, 0);
}

// Given the robot's base, every rollout moves the robot as the base
// controller lets it (Pbsto's base, config/robot.yaml): a fast turning
// plan, which the base slows to its speed cap and 1 rad/s^2, is predicted
// where the study's execution world takes it; the planning world without
// the base predicts it far off. The plan keeps its controls as the cap
// leaves them, so the robot is sent what the rollout ran.
TEST(Pbsto, RollsOutThroughTheBase)
{
  OffsetScene scene;
  const BaseConfig base = loadBaseConfig(std::string(GIC_SOURCE_DIR) + "/config/robot.yaml");
  const std::vector<Control> fast_turn(3, Control(-0.3, -0.4, 0.8, 0.0));
  for (const bool with_base : {true, false})
  {
    Pbsto planner(scene.model, plannerOptions(1), 0, with_base ? std::optional(base) : std::nullopt);
    const PbstoResult r = planner.optimize(scene.x0, fast_turn, 0, 1);
    ASSERT_EQ(r.plan.states.size(), 4u);
    World execution(scene.model);
    execution.limitCommandsAsTheBase(base.limits, base.mount);
    for (const Control& u : r.plan.controls) ASSERT_TRUE(execution.step(u, 1.0).ok);
    const double off = (r.plan.states.back().robot.head<3>() - execution.state().robot.head<3>()).norm();
    if (with_base)
    {
      EXPECT_LT(off, 1e-3);
      EXPECT_LT(r.plan.controls[0][kRobotRotation], 0.8);  // slowed as a whole
    }
    else
    {
      EXPECT_GT(off, 0.1);
    }
  }
}

// The gripper faces the near (-y) edge with a box between its fingers 5 cm
// from the edge; the controls push it off. feasibility.reject_unsafe decides
// whether such a candidate can be the plan.
struct BoxAtTheEdge
{
  BoxAtTheEdge()
  {
    Scene s;
    s.objects = {test::cylinder("target", 0.0, 0.15), test::box("object_1", 0.0, -0.25)};
    model = WorldModel::build(s, test::worldOptions());
    x0 = model->initialState();
    x0.robot << 0.0, -0.19, -M_PI / 2, 0.12;  // grasp point on the box
    push.assign(4, Control(0.0, -0.08, 0.0, 0.0));
  }
  bool dropsSomething(const Trajectory& t) const
  {
    for (const WorldState& x : t.states)
      if (!model->objectsOffTable(x).empty()) return true;
    return false;
  }
  std::shared_ptr<const WorldModel> model;
  WorldState x0;
  std::vector<Control> push;
};

TEST(Feasibility, APlanThatDropsAnObjectIsNeverChosen)
{
  BoxAtTheEdge scene;
  PlannerOptions o = plannerOptions(2);
  o.feasibility.reject_unsafe = false;
  const PbstoResult off = Pbsto(scene.model, o, 0).optimize(scene.x0, scene.push, 0, 3);
  ASSERT_TRUE(scene.dropsSomething(off.plan));  // the setup does push it off
  EXPECT_TRUE(std::isfinite(off.plan.cost));
  EXPECT_TRUE(off.safe);

  o.feasibility.reject_unsafe = true;
  Pbsto planner(scene.model, o, 0);
  const PbstoResult on = planner.optimize(scene.x0, scene.push, 0, 3);
  EXPECT_FALSE(on.safe);
  EXPECT_FALSE(on.plan.safe);
  EXPECT_TRUE(std::isinf(on.plan.cost));
  // Iterating from the push, some seeds find a safe plan: none of those drops
  // anything. (Without a safe result the loop would check nothing.)
  int safe = 0;
  for (std::uint64_t seed = 0; seed < 5; ++seed)
  {
    const PbstoResult r = planner.optimize(scene.x0, scene.push, 10, seed);
    if (!r.safe) continue;
    ++safe;
    EXPECT_FALSE(scene.dropsSomething(r.plan)) << seed;
  }
  EXPECT_GT(safe, 0) << "no seed found a safe plan: the test checked nothing";
}

// pbsto.update: weighted spends the K-th rollout on the cost-weighted mean
// of the K - 1 noisy samples. Those are best of K - 1's samples (same seed),
// so its one-iteration plan is never worse than that one's, is better for
// some seed, and costs one rollout more: as many as best of K.
TEST(Pbsto, WeightedUpdateNeverWorseThanBestOfTheSameSamples)
{
  OffsetScene scene;
  PlannerOptions o = plannerOptions(2);
  o.pbsto.update = PbstoUpdate::kBestOfK;
  Pbsto best_of_k(scene.model, o, 0);
  o.pbsto.samples -= 1;
  Pbsto best(scene.model, o, 0);
  o.pbsto.samples += 1;
  o.pbsto.update = PbstoUpdate::kWeightedMean;
  Pbsto weighted(scene.model, o, 0);
  int better = 0;
  for (std::uint64_t seed = 0; seed < 6; ++seed)
  {
    const PbstoResult b = best.optimize(scene.x0, scene.controls, 1, seed);
    const PbstoResult w = weighted.optimize(scene.x0, scene.controls, 1, seed);
    if (b.cut_short || w.cut_short) continue;
    EXPECT_LE(w.plan.cost, b.plan.cost) << seed;
    EXPECT_EQ(w.rollouts, b.rollouts + 1) << seed;
    EXPECT_EQ(w.rollouts, best_of_k.optimize(scene.x0, scene.controls, 1, seed).rollouts) << seed;
    better += w.plan.cost < b.plan.cost;
  }
  EXPECT_GT(better, 0);
}

}  // namespace
}  // namespace gic

namespace gic
{
namespace
{

// Pbsto::setTarget: a planner kept across goals plans the second goal as a
// fresh planner would, bit for bit.
TEST(Pbsto, AKeptPlannerPlansANewGoalAsAFreshOne)
{
  const auto model = WorldModel::build(makeRandomScene(3), test::worldOptions());
  const WorldState x0 = model->initialState();
  PlannerOptions o = plannerOptions(2);
  Pbsto kept(model, o, 0);
  kept.optimize(x0, straightLineControls(*model, x0, 0, 6, 0.04, 1.0), 3, 1);
  kept.setTarget(5);
  EXPECT_EQ(kept.cost().target(), 5);
  const auto toward5 = straightLineControls(*model, x0, 5, 6, 0.04, 1.0);
  Pbsto fresh(model, o, 5);
  ASSERT_NO_FATAL_FAILURE(test::expectSamePlan(kept.optimize(x0, toward5, 3, 2), fresh.optimize(x0, toward5, 3, 2)));
  EXPECT_THROW(kept.setTarget(model->objectCount()), std::invalid_argument);
  EXPECT_THROW(kept.setTarget(-1), std::invalid_argument);
}

}  // namespace
}  // namespace gic

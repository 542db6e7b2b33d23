#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "grasp_in_clutter/core/planning/pbsto.h"
#include "grasp_in_clutter/core/scene/random_scene.h"
#include "grasp_in_clutter/core/planning/straight_line.h"
#include "grasp_in_clutter/core/scene/uncertainty.h"
#include "test_helpers.h"

namespace gic {
namespace {

PlannerOptions plannerOptions(int threads) {
  PlannerOptions o = loadPlannerOptions(std::string(GIC_SOURCE_DIR) + "/config/planner.yaml");
  o.pbsto.threads = threads;
  return o;
}

// The target off to the side; the initial controls go straight ahead, so
// the straight line ends far from it and there is cost to remove.
struct OffsetScene {
  OffsetScene() {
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

TEST(Pbsto, LowersTheCostAndNeverRaisesIt) {
  OffsetScene scene;
  Pbsto planner(scene.model, plannerOptions(2), 0);
  const PbstoResult none = planner.optimize(scene.x0, scene.controls, 0, 1);
  const PbstoResult some = planner.optimize(scene.x0, scene.controls, 20, 1);
  EXPECT_EQ(none.iterations, 0);
  EXPECT_GT(some.iterations, 0);
  EXPECT_LT(some.plan.cost, 0.5 * none.plan.cost);
  // The cost each iteration keeps is never above the one before (lines 10-13).
  double previous = none.plan.cost;
  for (int iterations = 1; iterations <= 4; ++iterations) {
    const double cost = planner.optimize(scene.x0, scene.controls, iterations, 7).plan.cost;
    EXPECT_LE(cost, previous);
    previous = cost;
  }
}

// pbsto.max_speed, both positions: from initial controls under the cap, no
// sample (so no plan, the weighted mean included) moves faster in the plane;
// without it the noise takes some control past 0.1 m/s.
TEST(Pbsto, MaxSpeedCapsTheSampledControls) {
  OffsetScene scene;
  for (double cap : {0.0, 0.1}) {
    PlannerOptions o = plannerOptions(2);
    o.pbsto.max_speed = cap;
    const PbstoResult r = Pbsto(scene.model, o, 0).optimize(scene.x0, scene.controls, 20, 1);
    double fastest = 0.0;
    for (const Control& u : r.plan.controls) fastest = std::max(fastest, u.head<2>().norm());
    if (cap > 0.0) EXPECT_LE(fastest, cap + 1e-12);
    else EXPECT_GT(fastest, 0.1) << "the test needs a plan faster than the cap it checks";
  }
}

// replan.velocity_window's mechanism (Pbsto::StartMotion): the palm pushes a
// slippery box at 0.2 m/s and stops; the box slides on. A plan from the
// poses alone starts it at rest and predicts it still; one given the poses
// 40 ms earlier starts it sliding and predicts where it goes.
TEST(Pbsto, StartMotionContinuesAMovingWorld) {
  Scene s;
  ObjectSpec box = test::box("target", 0.0, 0.0);
  box.friction = 0.1;
  s.objects = {box};
  s.robot = {0.0, -0.12, M_PI / 2, 0.12};
  const auto model = WorldModel::build(s, test::worldOptions());
  World truth(model);
  truth.setState(model->initialState());
  const Control push(0.0, 0.2, 0.0, 0.0), halt = Control::Zero();
  ASSERT_TRUE(truth.step(push, 0.96).ok);
  StartMotion motion{truth.state(), 0.04};  // two 20 ms physics steps
  ASSERT_TRUE(truth.step(push, 0.04).ok);
  const WorldState x0 = truth.state();
  ASSERT_GT(x0.objects[0].position.y() - motion.earlier.objects[0].position.y(), 0.005) << "the box is not moving";
  ASSERT_TRUE(truth.step(halt, 1.0).ok);
  const Eigen::Vector3d slid_to = truth.state().objects[0].position;

  Pbsto planner(model, plannerOptions(1), 0);
  const auto error = [&](const StartMotion* m) {
    const PbstoResult r = planner.optimize(x0, {halt}, 0, 1, {}, m);
    return (r.plan.states.at(1).objects[0].position - slid_to).head<2>().norm();
  };
  const double from_rest = error(nullptr), moving = error(&motion);
  EXPECT_GT(from_rest, 0.01) << "from rest the box should stay where it was seen";
  EXPECT_LT(moving, 0.25 * from_rest);
}

TEST(Pbsto, PredictedStatesMatchAReplayOfTheControls) {
  OffsetScene scene;
  for (double settle : {0.0, 0.2}) {
    PlannerOptions o = plannerOptions(2);
    o.pbsto.settle_time = settle;
    Pbsto planner(scene.model, o, 0);
    const PbstoResult r = planner.optimize(scene.x0, scene.controls, 5, 3);
    ASSERT_EQ(r.plan.states.size(), r.plan.controls.size() + 1);
    World world(scene.model);
    world.setState(scene.x0);
    // with pbsto.settle_time the rollouts start after it, the robot still
    if (settle > 0.0)
      ASSERT_TRUE(world.stepPhysics(Control::Zero(), scene.model->stepsFor(settle)).ok);
    for (const Control& u : r.plan.controls) ASSERT_TRUE(world.step(u, 1.0).ok);
    EXPECT_EQ(world.state().robot, r.plan.states.back().robot) << settle;
    EXPECT_EQ(world.state().objects[0].position, r.plan.states.back().objects[0].position) << settle;
  }
}

TEST(Pbsto, SameResultForAnyNumberOfThreads) {
  // Paper scene 2, aimed off to the side so that the iterations have work.
  const auto model = WorldModel::build(makeRandomScene(2), test::worldOptions());
  const WorldState x0 = model->initialState();
  const std::vector<Control> controls(6, Control(0.02, 0.04, 0.0, 0.0));
  Pbsto one(model, plannerOptions(1), 0), two(model, plannerOptions(2), 0),
      three(model, plannerOptions(3), 0);
  const PbstoResult a = one.optimize(x0, controls, 4, 11);
  const PbstoResult b = two.optimize(x0, controls, 4, 11);
  const PbstoResult c = three.optimize(x0, controls, 4, 11);
  ASSERT_GT(a.iterations, 0);
  EXPECT_EQ(one.threads(), 1);
  EXPECT_EQ(two.threads(), 2);
  test::expectSamePlan(a, b);
  test::expectSamePlan(a, c);
  // And another seed explores differently.
  EXPECT_NE(one.optimize(x0, controls, 4, 12).plan.cost, a.plan.cost);
}

TEST(Pbsto, AnInterruptEndsTheIterationsEarly) {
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

TEST(Pbsto, StopsAtTheGoalAndCutsTheSequenceShort) {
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
TEST(Pbsto, ABrokenRolloutIsDiscarded) {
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


// goal.clear_between_fingers: off, the paper's pre-grasp region is the goal;
// on, a neighbour between the fingers makes the same state no goal.
TEST(Pbsto, ClearBetweenFingersSwitchDecidesTheGoal) {
  Scene s;
  s.objects = {test::box("target", 0.0, 0.0, 0.0, 0.03), test::box("object_1", 0.045, 0.0)};
  const auto model = WorldModel::build(s, test::worldOptions());
  WorldState state = model->initialState();
  state.robot << 0.0, -model->gripper().grasp_point, M_PI / 2, 0.12;
  PlannerOptions o = plannerOptions(1);
  o.goal.clear_between_fingers = false;
  EXPECT_TRUE(Pbsto(model, o, 0).graspReady(state));
  o.goal.clear_between_fingers = true;
  EXPECT_FALSE(Pbsto(model, o, 0).graspReady(state));
  state.objects[1].position.x() = 0.09;  // moved out of the fingers
  EXPECT_TRUE(Pbsto(model, o, 0).graspReady(state));
}


// cost.w_before, both positions: a 3 cm box between the fingers before the
// target (the state feasibility.clear_before_target backs off from). Line 1
// picks between pushing straight on, which keeps the box in line before the
// target at every action end, and backing out until the box is past the
// fingertips, which ends farther from the goal. Off (the paper's cost) the
// push is cheaper; on, each of its action ends is charged w_before and the
// way out wins.
TEST(Pbsto, WBeforeMakesAPlanThroughClutterBeforeTheTargetLose) {
  Scene s;
  s.objects = {test::box("target", 0.0, 0.0), test::box("object_1", 0.0, -0.045, 0.0, 0.03)};
  s.robot = {0.0, -0.09, M_PI / 2, 0.12};
  const auto model = WorldModel::build(s, test::worldOptions());
  const WorldState x0 = model->initialState();
  ASSERT_TRUE(model->clutterBeforeObject(x0, 0));
  const std::vector<Control> push(2, Control(0.0, 0.01, 0.0, 0.0));
  const std::vector<Control> out(2, Control(0.0, -0.08, 0.0, 0.0));
  for (double w_before : {0.0, 1000.0}) {
    PlannerOptions o = plannerOptions(2);
    o.cost.w_before = w_before;
    Pbsto planner(model, o, 0);
    const PbstoResult r = planner.optimize(x0, push, 0, 1, {out});
    ASSERT_EQ(r.plan.states.size(), 3u);
    const bool pushed = r.plan.controls.front()[kRobotY] > 0.0;
    if (w_before == 0.0) {
      EXPECT_TRUE(pushed) << "the straight push is the cheaper plan in the paper's cost";
      for (size_t t = 1; t < r.plan.states.size(); ++t)
        EXPECT_TRUE(model->clutterBeforeObject(r.plan.states[t], 0)) << "the push keeps the box in line, action " << t;
    } else {
      EXPECT_FALSE(pushed) << "charged " << w_before << " per action end in line, the push must lose";
      EXPECT_FALSE(model->clutterBeforeObject(r.plan.states.back(), 0));
    }
  }
}

// The gripper faces the near (-y) edge with a box between its fingers 5 cm
// from the edge; the controls push it off. feasibility.reject_unsafe decides
// whether such a candidate can be the plan.
struct BoxAtTheEdge {
  BoxAtTheEdge() {
    Scene s;
    s.objects = {test::cylinder("target", 0.0, 0.15), test::box("object_1", 0.0, -0.25)};
    model = WorldModel::build(s, test::worldOptions());
    x0 = model->initialState();
    x0.robot << 0.0, -0.19, -M_PI / 2, 0.12;  // grasp point on the box
    push.assign(4, Control(0.0, -0.08, 0.0, 0.0));
  }
  bool dropsSomething(const Trajectory& t) const {
    for (const WorldState& x : t.states)
      if (!model->objectsOffTable(x).empty()) return true;
    return false;
  }
  std::shared_ptr<const WorldModel> model;
  WorldState x0;
  std::vector<Control> push;
};

TEST(Feasibility, APlanThatDropsAnObjectIsNeverChosen) {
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
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const PbstoResult r = planner.optimize(scene.x0, scene.push, 10, seed);
    if (r.safe) EXPECT_FALSE(scene.dropsSomething(r.plan)) << seed;
  }
}


// pbsto.update: weighted spends the K-th rollout on the cost-weighted mean
// of the K - 1 noisy samples. Those are best of K - 1's samples (same seed),
// so its one-iteration plan is never worse than that one's, is better for
// some seed, and costs one rollout more: as many as best of K.
TEST(Pbsto, WeightedUpdateNeverWorseThanBestOfTheSameSamples) {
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
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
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


// Robust rollouts in three drawn worlds of paper scene 2 at high uncertainty:
// the plan is the same bit for bit on 1, 2 and 3 threads; it does more work
// than the nominal planner and, with worlds 0, exactly the nominal work.
TEST(RobustRollouts, SamePlanOnAnyNumberOfThreadsAndOffAtZeroWorlds) {
  const Scene truth = makeRandomScene(2);
  const Scene planning = makePlanningScene(truth, UncertaintyLevel::kHigh, 2);
  const auto model = WorldModel::build(planning, test::worldOptions());
  std::vector<std::shared_ptr<const WorldModel>> drawn;
  for (const Scene& s : makeRobustPlanningScenes(planning, UncertaintyLevel::kHigh, 3, 2))
    drawn.push_back(WorldModel::build(s, test::worldOptions()));
  ASSERT_EQ(drawn.size(), 3u);
  EXPECT_TRUE(makeRobustPlanningScenes(planning, UncertaintyLevel::kNone, 3, 2).empty());

  const WorldState x0 = model->initialState();
  const std::vector<Control> controls(6, Control(0.02, 0.04, 0.0, 0.0));
  auto plan = [&](int threads, int worlds) {
    PlannerOptions o = plannerOptions(threads);
    o.robust.worlds = worlds;
    Pbsto planner(model, o, 0);
    planner.setRobustModels(drawn);
    EXPECT_EQ(planner.robustWorlds(), worlds);
    return planner.optimize(x0, controls, 4, 11);
  };
  const PbstoResult a = plan(1, 3), b = plan(2, 3), c = plan(3, 3);
  ASSERT_GT(a.iterations, 0);
  test::expectSamePlan(a, b);
  test::expectSamePlan(a, c);
  EXPECT_EQ(a.rollouts, c.rollouts);

  PlannerOptions o = plannerOptions(2);
  o.robust.worlds = 0;
  Pbsto nominal(model, o, 0);
  const PbstoResult n = nominal.optimize(x0, controls, 4, 11);
  EXPECT_GT(a.rollouts, n.rollouts);
  const PbstoResult off = plan(2, 0);  // drawn models given, but 0 worlds asked for
  EXPECT_EQ(off.rollouts, n.rollouts);
  EXPECT_EQ(off.plan.cost, n.plan.cost);
}


// pbsto.fine_samples: samples past K - fine_samples use sampling_stddev *
// fine_scale. With every sample fine at scale 0 they all equal the nominal,
// so nothing improves; with none fine, the iteration finds a better plan.
TEST(Pbsto, FineSamplesUseTheSmallerNoise) {
  OffsetScene scene;
  PlannerOptions o = plannerOptions(2);
  o.pbsto.update = PbstoUpdate::kBestOfK;
  o.pbsto.fine_scale = 0.0;
  o.pbsto.fine_samples = o.pbsto.samples;
  const PbstoResult still = Pbsto(scene.model, o, 0).optimize(scene.x0, scene.controls, 3, 1);
  EXPECT_EQ(still.plan.controls, scene.controls);
  o.pbsto.fine_samples = 0;
  const PbstoResult moved = Pbsto(scene.model, o, 0).optimize(scene.x0, scene.controls, 3, 1);
  EXPECT_NE(moved.plan.controls, scene.controls);
  EXPECT_LT(moved.plan.cost, still.plan.cost);
}

}  // namespace
}  // namespace gic

namespace gic {
namespace {

// Two boxes overlapping by 1.5 cm at observed poses (as objects do when the
// planning world's sizes are larger than the true ones), one just outside
// the safe zone; the robot standing still. `apart` is the scene as built.
struct OverlappingBoxes {
  std::shared_ptr<const WorldModel> model = [] {
    Scene s;
    s.objects = {test::cylinder("target", 0.0, 0.0), test::box("object_1", 0.0, 0.23),
                 test::box("object_2", 0.0, 0.28)};
    return WorldModel::build(s, test::worldOptions());
  }();
  WorldState apart = model->initialState();
  WorldState overlapping = [this] {
    WorldState x = apart;
    x.objects[2].position.y() = 0.255;  // 1.5 cm into object_1
    return x;
  }();
  std::vector<Control> still = std::vector<Control>(3, Control::Zero());

  PbstoResult plan(const WorldState& x0, double settle, double depth) const {
    PlannerOptions o = plannerOptions(2);
    o.pbsto.settle_time = settle;
    o.pbsto.settle_overlap_depth = depth;
    return Pbsto(model, o, 0).optimize(x0, still, 0, 1);
  }
};

// pbsto.settle_time: without settling, MuJoCo pushes the boxes apart in the
// first step of every rollout and the edge term charges e^(k * push) for
// it, whatever the robot does; settled first, the robot standing still costs
// next to nothing, and the plan starts from the separated boxes.
TEST(Settling, OverlapsAreResolvedBeforeTheRolloutsCount) {
  const OverlappingBoxes b;
  const WorldState& x0 = b.overlapping;
  const PbstoResult raw = b.plan(x0, 0.0, 0.0);
  EXPECT_EQ(raw.plan.states.front().objects[2].position, x0.objects[2].position);
  const PbstoResult settled = b.plan(x0, 0.2, 0.0);
  // The rest is the goal term: the robot is 35 cm from the target.
  EXPECT_GT(raw.plan.cost - settled.plan.cost, 1e3);
  EXPECT_GT(settled.plan.states.front().objects[2].position.y() - 0.255, 0.003);
  // The robot was held still while the boxes settled.
  EXPECT_LT((settled.plan.states.front().robot - x0.robot).norm(), 1e-3);
}

// pbsto.settle_overlap_depth, both positions: the boxes overlapping by
// 1.5 cm settle when the depth is under 1.5 cm, as with settle_time alone;
// at 2 cm, and wherever nothing overlaps, the rollouts start from the
// observation itself, the plan bit for bit the one without settling.
TEST(Settling, OnlyWhereTheObservedPosesOverlapWhenAsked) {
  const OverlappingBoxes b;
  const double settled_y = b.plan(b.overlapping, 0.2, 0.0).plan.states.front().objects[2].position.y();
  ASSERT_GT(settled_y - 0.255, 0.003);
  EXPECT_EQ(b.plan(b.overlapping, 0.2, 0.005).plan.states.front().objects[2].position.y(), settled_y);
  test::expectSamePlan(b.plan(b.overlapping, 0.2, 0.02), b.plan(b.overlapping, 0.0, 0.0));
  test::expectSamePlan(b.plan(b.apart, 0.2, 0.005), b.plan(b.apart, 0.0, 0.0));
  EXPECT_NE(b.plan(b.apart, 0.2, 0.0).plan.cost, b.plan(b.apart, 0.0, 0.0).plan.cost)
      << "settling every call moves things";
}

}  // namespace
}  // namespace gic

namespace gic {
namespace {

// Pbsto::setGoal: a planner kept across goals plans the second goal as a
// fresh planner would, bit for bit, and charges the new time budget.
TEST(Pbsto, AKeptPlannerPlansANewGoalAsAFreshOne) {
  const auto model = WorldModel::build(makeRandomScene(3), test::worldOptions());
  const WorldState x0 = model->initialState();
  PlannerOptions o = plannerOptions(2);
  Pbsto kept(model, o, 0);
  kept.optimize(x0, straightLineControls(*model, x0, 0, 6, 0.04, 1.0), 3, 1);
  kept.setGoal(5, 42.0);
  EXPECT_EQ(kept.cost().target(), 5);
  EXPECT_EQ(kept.options().replan.time_limit, 42.0);
  const auto toward5 = straightLineControls(*model, x0, 5, 6, 0.04, 1.0);
  o.replan.time_limit = 42.0;
  Pbsto fresh(model, o, 5);
  test::expectSamePlan(kept.optimize(x0, toward5, 3, 2), fresh.optimize(x0, toward5, 3, 2));
  EXPECT_THROW(kept.setGoal(model->objectCount(), 42.0), std::invalid_argument);
  EXPECT_THROW(kept.setGoal(0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace gic

// What the executors' tests share: the scenes, the options, and worlds
// that count what the executors do (test_executors.cpp, test_recovery.cpp,
// test_overlap.cpp).
#pragma once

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


}  // namespace
}  // namespace gic

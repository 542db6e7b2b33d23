// The in-process execution world of the simulation study: a MuJoCo World of
// the true scene with Eq. (3) velocity noise. Observations are the true
// poses, as in the paper's simulations (Alg. 2 line 7 observes the execution
// world); the planning world's pose noise thus only misleads the initial
// plan, its shape, mass and friction noise every prediction. An object's
// height is shifted by the difference of its half-heights in the two scenes,
// so that the planning model's object stands on the table, not in it. With a
// base, its commands go through the base's limits (World::limitCommandsAsTheBase),
// as the stack's base controller puts them between the planner and the robot.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "grasp_in_clutter/core/base/robot_config.h"
#include "grasp_in_clutter/core/physics/world.h"
#include "grasp_in_clutter/core/planning/execution_world.h"

namespace gic
{

class SimExecutionWorld : public ExecutionWorld
{
public:
  SimExecutionWorld(std::shared_ptr<const WorldModel> truth, const Scene& planning_scene, double velocity_noise,
                    std::uint64_t noise_seed, const std::optional<BaseConfig>& base = std::nullopt);

  WorldState observe() override;
  bool execute(const Control& u, double duration, std::string& problem) override;
  bool closeGripper(int object, const Control& closing, double duration) override;
  void stop() override {}
  // An action in parts runs on its own grid of physics steps: each part ends
  // on the step nearest its time from the action's start, so the parts add
  // up to the whole action's steps and actionTime() is when an observation
  // was really taken (rounding each part alone made an overlapped action
  // 49 steps long and its 50 ms velocity window 40 ms).
  bool startAction(const Control& u, double duration, double run_for, std::string& problem) override;
  bool continueAction(double until, std::string& problem) override;
  double actionTime() const override;

  World& world() { return world_; }
  WorldState trueState() const { return world_.state(); }

private:
  bool runSteps(const Control& u, int steps, std::string& problem);

  World world_;
  std::vector<double> height_offset_;  // planning half-height minus true half-height
  int action_steps_ = 0;               // physics steps of the action in parts so far
};

}  // namespace gic

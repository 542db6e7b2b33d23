#include "grasp_in_clutter/core/study/sim_execution_world.h"

#include <algorithm>
#include <stdexcept>

namespace gic
{

SimExecutionWorld::SimExecutionWorld(std::shared_ptr<const WorldModel> truth, const Scene& planning_scene,
                                     double velocity_noise, std::uint64_t noise_seed,
                                     const std::optional<BaseConfig>& base)
  : world_(std::move(truth))
{
  const Scene& true_scene = world_.worldModel().scene();
  if (planning_scene.objects.size() != true_scene.objects.size())
    throw std::invalid_argument("the planning scene and the true scene have different objects");
  for (size_t i = 0; i < true_scene.objects.size(); ++i)
  {
    const ObjectSpec& t = true_scene.objects[i];
    const ObjectSpec& p = planning_scene.objects[i];
    height_offset_.push_back(0.5 * (p.height - t.height));
  }
  world_.setVelocityNoise(velocity_noise, noise_seed);
  if (base) world_.limitCommandsAsTheBase(base->limits, base->mount);
}

WorldState SimExecutionWorld::observe()
{
  WorldState x = world_.state();
  for (size_t i = 0; i < x.objects.size(); ++i)
  {
    // Only an upright object stands on its base; shifting a tilted or fallen
    // one could push it into the table, and the planning physics then blows up.
    if (x.objects[i].tilt() < WorldModel::kUprightTilt) x.objects[i].position.z() += height_offset_[i];
  }
  return x;
}

bool SimExecutionWorld::execute(const Control& u, double duration, std::string& problem)
{
  return runSteps(u, world_.worldModel().stepsFor(duration), problem);
}

bool SimExecutionWorld::runSteps(const Control& u, int steps, std::string& problem)
{
  const StepResult r = world_.stepPhysics(u, steps);
  if (!r.ok) problem = "execution world: " + r.problem;
  return r.ok;
}

bool SimExecutionWorld::startAction(const Control& u, double duration, double run_for, std::string& problem)
{
  (void)duration;
  pending_control_ = u;
  action_steps_ = 0;
  return continueAction(run_for, problem);
}

bool SimExecutionWorld::continueAction(double until, std::string& problem)
{
  const int until_step = until > 0.0 ? world_.worldModel().stepsFor(until) : 0;
  const int steps = until_step - action_steps_;
  if (steps <= 0) return true;
  action_steps_ = until_step;
  return runSteps(pending_control_, steps, problem);
}

double SimExecutionWorld::actionTime() const
{
  return action_steps_ * world_.worldModel().model()->opt.timestep;
}

bool SimExecutionWorld::closeGripper(int object, const Control& closing, double duration)
{
  return world_.closeGripper(object, closing, duration);
}

}  // namespace gic

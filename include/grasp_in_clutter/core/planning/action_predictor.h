// Ours: the state at the end of an action, rolled out in the planning world.
// Overlapped re-planning predicts the end of the action under way to plan
// from it, and a back-off is rolled out before it runs (back_off.h). Its own
// World (mjData), apart from PBSTO's workers, so that it may run while they
// plan; built once per run.
#pragma once

#include <memory>
#include <optional>

#include "grasp_in_clutter/core/base/robot_config.h"
#include "grasp_in_clutter/core/physics/world.h"

namespace gic
{

class ActionPredictor
{
public:
  // freeze_margin and base: pbsto.freeze_margin and the planner's base, so
  // that a prediction is made as PBSTO's rollouts are (frozen_objects.h).
  ActionPredictor(std::shared_ptr<const WorldModel> planning_model, double freeze_margin,
                  const std::optional<BaseConfig>& base = std::nullopt)
    : freeze_margin_(freeze_margin), base_(base)
  {
    setModel(std::move(planning_model));
  }
  // The same scene with other object sizes (size_growth.h): a new World.
  void setModel(std::shared_ptr<const WorldModel> planning_model)
  {
    world_ = std::make_unique<World>(std::move(planning_model));
    if (freeze_margin_ > 0.0) world_->enableFreezing(freeze_margin_);
    if (base_) world_->limitCommandsAsTheBase(base_->limits, base_->mount);
  }

  // `rest` seconds of u from x, observed at the lead point, with the
  // velocities of the change from `earlier`, observed `window` seconds
  // before (window 0: from rest, as every rollout starts). x itself if the
  // physics breaks.
  WorldState predict(const WorldState& earlier, const WorldState& x, double window, const Control& u, double rest)
  {
    world_->setState(x);
    if (window > 0.0) world_->setVelocitiesFrom(earlier, x, window);
    if (!world_->stepPhysics(u, world_->worldModel().stepsFor(rest)).ok) return x;
    return world_->state();
  }
  // From rest: `duration` seconds of u from x.
  WorldState predict(const WorldState& x, const Control& u, double duration) { return predict(x, x, 0.0, u, duration); }

private:
  double freeze_margin_;
  std::optional<BaseConfig> base_;
  std::unique_ptr<World> world_;
};

}  // namespace gic

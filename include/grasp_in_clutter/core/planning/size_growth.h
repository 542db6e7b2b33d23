// Ours (replan.size_growth): the planning world learns its objects' sizes
// from what the executed actions did. At high uncertainty the planning
// world's sizes are centimetres off (docs/notebook/planning_world_sizes.md),
// and a push the model does not see is predicted again at every re-plan.
// After each action, the action is replayed in the planning world from the
// state observed before it. An object that moved more than that replay
// predicted met a contact the model lacks. A chain of pushes is explained
// from the gripper outward: the surprised object nearest the gripper's path
// grows (a cylinder's diameter; a box's sides, shared as the missed motion
// lies along them) by twice the motion missed, since a face moves by half
// its side's growth; at most replan.size_growth per action, and only as far
// as it fits beside the others at the observed poses. The action is then
// replayed in the grown world and the next object still surprised grows,
// each once an action. Nothing ever shrinks: an object that moved less than
// predicted may be heavier or rougher as well as smaller.
#pragma once

#include <memory>
#include <optional>

#include "grasp_in_clutter/core/base/robot_config.h"
#include "grasp_in_clutter/core/physics/world.h"
#include "grasp_in_clutter/core/physics/world_model.h"
#include "grasp_in_clutter/core/physics/world_state.h"

namespace gic
{

class SizeGrowth
{
public:
  // An object must move this much more than predicted to be grown [m]: well
  // above the creep of an object at rest under Eq. (3)'s noise at high
  // (about 0.2 mm an action).
  static constexpr double kSurprise = 0.005;
  struct Update
  {
    std::shared_ptr<const WorldModel> model;  // the grown planning world; null when nothing grew
    int rollout_actions = 0;                  // the replays, one action each, charged as PBSTO's are
  };

  // model: the planning world; freeze_margin and base as Pbsto's rollouts
  // (ActionPredictor); max_growth: replan.size_growth [m], > 0.
  SizeGrowth(std::shared_ptr<const WorldModel> model, double freeze_margin, const std::optional<BaseConfig>& base,
             double max_growth);

  // After an action u of `duration` s that began at rest in `before` and
  // ended in `after` (both observed).
  Update observe(const WorldState& before, const Control& u, double duration, const WorldState& after);

  const WorldModel& model() const { return *model_; }

private:
  void replayIn(std::shared_ptr<const WorldModel> model);

  std::shared_ptr<const WorldModel> first_;  // kept alive: the run's other parts still refer to it
  std::shared_ptr<const WorldModel> model_;
  double freeze_margin_;
  std::optional<BaseConfig> base_;
  double max_growth_;
  std::unique_ptr<World> replay_;  // on model_
};

}  // namespace gic

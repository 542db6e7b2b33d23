// The task's predicates on an observed or predicted state, from the task's
// regions (config/world.yaml): the target ready to be grasped, and what the
// task forbids. The executors, the recovery policy and PBSTO's goal test
// all ask them.
#pragma once

#include "grasp_in_clutter/core/physics/world_model.h"
#include "grasp_in_clutter/core/physics/world_state.h"

namespace gic
{

struct GraspTask
{
  const WorldModel& model;
  int target;

  // The target is in the pre-grasp region: ready to be grasped.
  bool graspReady(const WorldState& state) const { return model.inPregrasp(state, target); }
  // An object off the table, or the target toppled.
  bool forbids(const WorldState& state) const
  {
    for (int i = 0; i < model.objectCount(); ++i)
      if (model.objectOffTable(state, i)) return true;
    return model.objectToppled(state, target);
  }
};

}  // namespace gic

// Ours (replan.close_turns_deg): turning the gripper about the target before
// it closes, when the planning world predicts that closing where it is
// would not hold the target.
//
// In the study's not-held runs the target was in the pre-grasp region with a
// neighbour resting against its side, between the fingers: the finger on
// that side closes on the neighbour and the target is held by one finger only
// (docs/notebook/levers.md, "Not held: a neighbour against the target's side"). Turned about
// the target, the gripper closes across another of the target's sides, with
// the neighbour before the fingertips or beside the palm instead.
#pragma once

#include <vector>

#include "grasp_in_clutter/core/physics/world_model.h"
#include "grasp_in_clutter/core/physics/world_state.h"

namespace gic {

// `steps` controls of `duration` s each that carry the gripper along the
// circle about the object's centre, turning it by `angle` [rad] in all, and
// end with the grasp point on the object's centre (angle 0: the gripper
// only slides to centre the object on the grasp point).
std::vector<Control> turnAboutObject(const WorldModel& model, const WorldState& state, int object, double angle,
                                     int steps, double duration);

}  // namespace gic

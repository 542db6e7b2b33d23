// Ours: the back-off, a scripted motion straight back along the gripper's
// heading over one action, after which the executors plan afresh (no safe
// candidate, clutter before the target, stuck, a grasp that did not hold).
#pragma once

#include "grasp_in_clutter/core/physics/world_state.h"
#include "grasp_in_clutter/core/planning/action_predictor.h"
#include "grasp_in_clutter/core/planning/pbsto.h"

namespace gic
{

// Straight back along the gripper's heading at `speed` [m/s].
Control backAlongHeading(const WorldState& x, double speed);

// The back-off from x: feasibility.backoff_distance, or farther when another
// object is between the fingers, until the fingertips are past it
// (feasibility.backoff_clear_distance). The back-off is blind behind the
// palm, so the planning world rolls it out first: when it predicts that the
// back-off pushes an object to the edge (off the table, the target toppled:
// GraspTask::forbids; or pushed over 1 cm to end outside the cost's safe
// zone), it is shortened, to backoff_distance and then to a half and a
// quarter of it, the first that is predicted not to; none: the shortest.
Control backOffControl(const Pbsto& planner, ActionPredictor& predictor, const WorldState& x);

}  // namespace gic

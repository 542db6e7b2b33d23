// Ours: the recovery policy of OR and NR. When an executor stops following
// its plan, backs off and plans afresh, and where the fresh plan starts:
// the triggers (a grasp not held, no safe candidate, clutter before the
// target, stuck) and the memory of the sides that met clutter. One per run.
#pragma once

#include "grasp_in_clutter/core/planning/fresh_start.h"
#include "grasp_in_clutter/core/planning/pbsto.h"
#include "grasp_in_clutter/core/planning/run_result.h"

namespace gic
{

class Recovery
{
public:
  explicit Recovery(const Pbsto& planner);

  // A back-off for `reason`, due before the next action.
  void request(BackOffReason reason);
  bool pending() const { return pending_; }
  // Takes the pending back-off: the executor runs it now. Its reason.
  BackOffReason take();

  // feasibility.reject_unsafe: no candidate of `plan` was safe.
  bool unsafe(const PbstoResult& plan) const;
  // feasibility.clear_before_target, on the state observed after an action:
  // another object in line before the target. Remembers the side
  // (approach.avoid_failed_deg), requests a back-off, and leaves the
  // straight line (the push that failed) out of the next fresh start.
  bool clutterAhead(const WorldState& now);
  // feasibility.stuck_replans, after each of OR's line-12 re-plans: that
  // many in a row whose plan misses the goal request a back-off.
  void afterReplan(const PbstoResult& plan);

  // The initial sequences of a plan at x (fresh_start.h): the first plan's,
  // or, afresh, less the straight line after clutter.
  FreshStart initialStart(const WorldState& x);
  FreshStart freshStart(const WorldState& x);

private:
  const Pbsto& planner_;
  FailedApproaches failed_;  // the sides that met clutter
  bool pending_ = false;
  BackOffReason reason_ = BackOffReason::kUnsafe;
  bool skip_straight_ = false;  // the next fresh start leaves the straight line out
  int stuck_ = 0;               // line-12 re-plans in a row whose plan misses the goal
};

}  // namespace gic

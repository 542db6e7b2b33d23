// What a plan starts from (Alg. 1's initial controls u_{0:n-1}): the paper's
// straight line, and ours, the approach paths and a memory of the sides that
// failed.
//
// Ours (approach.avoid_failed_deg): the sides from which this run already
// met clutter before the target, so that a plan made afresh tries another.
//
// Why: the approach paths are turned from the straight line to the target as
// seen from where the gripper is. A back-off goes straight back along the
// heading, so from there the straight line is the approach that just failed
// and a +-30 degree path is the one that failed before it. In the study's
// timeouts (scene 68 at high, README "Approaches that failed before") OR
// backed off 16 times, arriving at 87, 117 and 148 degrees in turn, each time
// into the same box. A careful operator tries each side once; when every side
// has been tried, the clutter cannot be gone round and the run goes through
// it, as without the back-off.
//
// Ours (approach.prefer_clear): once the run has met clutter, a side is also
// left out when its goal pose, with nothing moved, already has another
// object in line before the target. Why: a remembered heading is where the
// gripper *met* the clutter, and the refined plan meets it before it has
// turned to its arrival heading, so each back-off blocks a side a few
// degrees from the last and the gripper walks round the target (the
// circling timeouts, README "Sides that are clear"). Tested on the goal pose
// the test does not turn with the gripper: it asks where the neighbours are.
#pragma once

#include <vector>

#include "grasp_in_clutter/core/planning/planner_options.h"
#include "grasp_in_clutter/core/physics/world_model.h"
#include "grasp_in_clutter/core/physics/world_state.h"

namespace gic {

class FailedApproaches {
 public:
  // window [rad]: a heading this close to a remembered one is that side
  // again; 0 switches the memory off (nothing is remembered or blocked).
  explicit FailedApproaches(double window) : window_(window) {}

  bool enabled() const { return window_ > 0.0; }
  // The gripper's heading where it met clutter before the target.
  void remember(double heading);
  // An approach arriving at this heading would repeat a failed one.
  bool blocks(double heading) const;
  // Every offered approach is blocked: forget the headings and stop backing
  // off from clutter for the rest of the run (exhausted()).
  void exhaust();
  bool exhausted() const { return exhausted_; }
  const std::vector<double>& headings() const { return headings_; }

 private:
  double window_;
  std::vector<double> headings_;
  bool exhausted_ = false;
};

// Ours (feasibility.clear_before_target): whether the run at `now`, having
// backed off from clutter before the target from the states `earlier`,
// backs off again: another object is in line before the target
// (WorldModel::clutterBeforeObject within feasibility.clear_reach), fewer
// than feasibility.clear_attempts back-offs so far (0: no limit), not every
// side failed, (feasibility.clear_once_per_side) not on a side that has
// failed before, and (feasibility.clear_repeat_distance) not from where an
// earlier one started, and (feasibility.clear_needs_open_side) a side that
// the plan afresh would offer, the straight line and this heading left out,
// is clear (sideIsClear). Otherwise the run goes on through the clutter.
bool backOffFromClutter(const WorldModel& model, const PlannerOptions& o, const WorldState& now, int target,
                        const std::vector<WorldState>& earlier, const FailedApproaches& failed);

// An approach arriving at `heading` (the target at the grasp point) meets no
// other object in line before the target, nothing moved
// (WorldModel::clutterBeforeObject within feasibility.clear_reach): at its
// goal pose, or (approach.clear_along_approach) every centimetre of the
// straight stretch before it, as far back as the target is within reach.
bool sideIsClear(const WorldModel& model, const WorldState& x, int target, double heading,
                 const PlannerOptions& o);

// The initial sequences of a plan made afresh, the first one and the others
// rolled out beside it (Pbsto::optimize): the straight line and the approach
// paths (approach.angles_deg) arriving at bearing + angle, less the straight
// line when `skip_straight` (it is the push that failed) and less every one
// that `failed` blocks. When that leaves none, failed.exhaust() and all are
// offered again (less the straight line when `skip_straight`). With
// approach.prefer_clear and a heading remembered, of those the ones that are
// not clear (sideIsClear) are left out, unless none is.
struct FreshStart {
  std::vector<Control> first;
  std::vector<std::vector<Control>> others;
};
FreshStart freshStart(const WorldModel& model, const WorldState& x, int target, const PlannerOptions& o,
                      bool skip_straight, FailedApproaches& failed);

// The paper's straight line (replan.initial_actions at replan.initial_speed;
// ours, replan.line_to_goal: long enough to reach the target).
std::vector<Control> initialLine(const WorldModel& model, const WorldState& x, int target,
                                 const PlannerOptions& o);

}  // namespace gic

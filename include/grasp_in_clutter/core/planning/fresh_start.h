// What a plan starts from (Alg. 1's initial controls u_{0:n-1}): the paper's
// straight line and, ours, the approach paths, less the sides that failed.
//
// Ours (approach.avoid_failed_deg): the sides from which this run already
// met clutter before the target, so that a plan made afresh tries another.
// A back-off goes straight back along the heading, so from there the
// straight line is the approach that just failed. A careful operator tries
// each side once; when every side has been tried, the clutter cannot be
// gone round and the run goes through it.
//
// Which side is clear of clutter is the cost's to say, not this file's: the
// planning terminal's detour (cost.w_detour, ClutterField) charges every
// plan, fresh or not, for the clutter between its end and the target.
#pragma once

#include <vector>

#include "grasp_in_clutter/core/physics/world_model.h"
#include "grasp_in_clutter/core/physics/world_state.h"
#include "grasp_in_clutter/core/planning/planner_options.h"

namespace gic
{

class FailedApproaches
{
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

// Ours (feasibility.clear_before_target): the run at `now` backs off: another
// object is in line before the target (WorldModel::clutterBeforeObject
// within PlannerConstants::kClearReach) and not every side has failed yet.
bool backOffFromClutter(const WorldModel& model, const PlannerOptions& o, const WorldState& now, int target,
                        const FailedApproaches& failed);

// The initial sequences of a plan made afresh, the first one and the others
// rolled out beside it (Pbsto::optimize): the straight line and the approach
// paths (approach.angles_deg) arriving at bearing + angle, less the straight
// line when `skip_straight` (it is the push that failed) and less every one
// that `failed` blocks. When that leaves none, failed.exhaust() and all are
// offered again (less the straight line when `skip_straight`).
struct FreshStart
{
  std::vector<Control> first;
  std::vector<std::vector<Control>> others;
};
FreshStart freshStart(const WorldModel& model, const WorldState& x, int target, const PlannerOptions& o,
                      bool skip_straight, FailedApproaches& failed);

// The paper's straight line: replan.initial_actions at replan.initial_speed.
std::vector<Control> initialLine(const WorldModel& model, const WorldState& x, int target, const PlannerOptions& o);

}  // namespace gic

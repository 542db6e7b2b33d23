// One run of OR (Alg. 2): what its algorithm (online_replanning.cpp) and its
// schedule (schedule.h) share. The plan in force, the planner and the
// run's tracker, predictor and recovery policy, and the plans both make.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "grasp_in_clutter/core/planning/action_predictor.h"
#include "grasp_in_clutter/core/planning/execution_tracker.h"
#include "grasp_in_clutter/core/planning/pbsto.h"
#include "grasp_in_clutter/core/planning/recovery.h"

namespace gic
{

// The plan's next action stands (or there is none). A straight line that
// has arrived (straight_line.h) stands for the rest of its length; on the
// robot a planned stand is a zero twist while the target is not yet in the
// gripper (docs/notebook/overlap.md, "Planned stands").
bool standsNext(const Trajectory& p);

struct OrRun
{
  OrRun(Pbsto& planner, ActionPredictor& predictor, ExecutionTracker& tracker, std::uint64_t seed);

  Pbsto& planner;
  ActionPredictor& predictor;
  ExecutionTracker& tracker;
  const PlannerOptions& o;
  const int target;
  PbstoResult plan;   // the plan in force
  Recovery recovery;  // ours: when to back off and plan afresh, and from where

  // Each PBSTO call of the run draws its noise from seed + its index.
  std::uint64_t nextSeed() { return seed_ + calls_++; }

  // Lines 8-10: re-plan when the plan in force (already shifted past the
  // action just run) no longer ends in the goal, when x deviates from its
  // prediction by more than SD_thresh, or when fewer than n_min actions are
  // left (ours: or the next one stands; the loop grasps first if the target is there).
  bool needsReplan(const Trajectory& p, const WorldState& x) const;
  // Line 11: the shifted plan and one straight step from its predicted end.
  std::vector<Control> warmStart(const Trajectory& p) const;
  // Ours (replan.fresh_line): line 12's candidates beside the warm start.
  std::vector<std::vector<Control>> replanAlternatives(const WorldState& x) const;
  // Line 12: the re-plan from x with FewIter.
  PbstoResult replan(const WorldState& x, const Trajectory& p);
  // One straight step toward the target from x (line 11's step).
  Control straightStep(const WorldState& x) const;

  // Ours: a fresh plan from x (fresh_start.h), the robot waiting for it.
  std::optional<Outcome> planAfresh(const WorldState& x);
  // PBSTO from a fresh start at x; `enough` may end it early.
  PbstoResult freshPlan(const WorldState& x, const Pbsto::Enough& enough = {});

private:
  const std::uint64_t seed_;
  std::uint64_t calls_ = 0;
};

}  // namespace gic

// A record of one run for looking at it afterwards (scripts/plot_run.py): the
// true and planning scenes, every executed control with the state observed
// after it and the state the current plan predicted there, every plan's
// predicted states, every back-off with the rule that made it, the state
// after the gripper closed, and the planning world's sizes at the end, as
// it learnt them (replan.size_growth). Written as one JSON file per run by
// `experiment --trace DIR`.
#pragma once

#include <string>
#include <vector>

#include "grasp_in_clutter/core/planning/pbsto.h"
#include "grasp_in_clutter/core/planning/run_result.h"
#include "grasp_in_clutter/core/scene/scene.h"

namespace gic
{

class RunTrace
{
public:
  RunTrace(const Scene& truth, const Scene& planning, double safe_zone_margin, const WorldModel& model);

  // `hooks` with the recording added; the original hooks still run.
  RunHooks record(RunHooks hooks);
  // The state the run started from (before the first plan).
  void start(const WorldState& x) { initial_ = x; }
  // Writes the trace; `header` is put in as is ("scene_seed": 3, ...).
  // `learnt`: the planning world's scene at the end of the run.
  void write(const std::string& path, const std::string& header, const RunResult& result,
             const WorldState& final_state, const Scene& learnt) const;

private:
  struct Plan
  {
    int at_action;  // the number of actions executed when it was made
    Trajectory trajectory;
  };
  struct Step
  {
    Control control;
    WorldState observed;
  };
  Scene truth_, planning_;
  double safe_zone_margin_;
  double grasp_point_, pregrasp_half_length_, pregrasp_half_width_;
  WorldState initial_;
  std::vector<Plan> plans_;
  std::vector<Step> steps_;
};

}  // namespace gic

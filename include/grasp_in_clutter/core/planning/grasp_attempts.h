// Closes the gripper on the target when it is in the pre-grasp region, and
// says how the run goes on: held (it succeeds), an object dropped while
// closing, or not held. Not held with replan.grasp_attempts left, it opens
// the gripper again and the executor backs off and plans again.
#pragma once

#include <optional>
#include <string>

#include "grasp_in_clutter/core/physics/world_model.h"
#include "grasp_in_clutter/core/planning/action_runner.h"
#include "grasp_in_clutter/core/planning/cost.h"
#include "grasp_in_clutter/core/planning/execution_world.h"
#include "grasp_in_clutter/core/planning/planner_options.h"
#include "grasp_in_clutter/core/planning/run_result.h"

namespace gic
{

// How a run ends, and what to tell of it (RunResult::message; empty: the
// run's own message for the outcome, ExecutionTracker::finish).
struct RunEnd
{
  Outcome outcome;
  std::string message;
};

class GraspAttempts
{
public:
  GraspAttempts(ExecutionWorld& world, ActionRunner& actions, const WorldModel& model, const CostModel& cost,
                const ReplanOptions& options, RunResult& result);

  // One closing. Returns how the run ends, or nothing when the gripper is
  // open again for another attempt.
  std::optional<RunEnd> attempt();
  // c_g where the gripper began the closing the run ends in: the closing is
  // not one of the executed controls, so Eq. (2)'s x_n is its start.
  const std::optional<double>& closingTerminal() const { return closing_terminal_; }

private:
  std::optional<RunEnd> openAgain();

  ExecutionWorld& world_;
  ActionRunner& actions_;
  const WorldModel& model_;
  const CostModel& cost_;
  const ReplanOptions& options_;
  RunResult& result_;
  int attempts_ = 0;
  std::optional<double> closing_terminal_;
};

}  // namespace gic

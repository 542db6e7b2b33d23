// The bodies of the two executors, each over the tracker of one run
// (replanning.cpp runs them, stopping the robot on every way out):
// online_replanning.cpp is Alg. 2 and naive_replanning.cpp Alg. 3, each
// with our additions at named points (recovery.h). And the step both take
// when the recovery policy asks: the back-off, executed.
#pragma once

#include <cstdint>
#include <optional>

#include "grasp_in_clutter/core/planning/action_predictor.h"
#include "grasp_in_clutter/core/planning/execution_tracker.h"
#include "grasp_in_clutter/core/planning/pbsto.h"
#include "grasp_in_clutter/core/planning/run_result.h"

namespace gic
{

// `predictor`: the run's, for the back-offs and the overlapped predictions.
RunResult onlineReplanning(Pbsto& planner, ActionPredictor& predictor, ExecutionTracker& tracker, std::uint64_t seed);
RunResult naiveReplanning(Pbsto& planner, ActionPredictor& predictor, ExecutionTracker& tracker, std::uint64_t seed);

// The run's record of a back-off about to start (RunResult::back_offs).
void noteBackOff(ExecutionTracker& tracker, BackOffReason reason);
// Records and executes the back-off from the current state (back_off.h).
std::optional<Outcome> backOff(const Pbsto& planner, ActionPredictor& predictor, ExecutionTracker& tracker,
                               BackOffReason reason);

}  // namespace gic

#include "grasp_in_clutter/core/planning/replanning.h"

#include <exception>
#include <string>

#include "grasp_in_clutter/core/planning/back_off.h"
#include "grasp_in_clutter/core/planning/execution_tracker.h"
#include "grasp_in_clutter/core/planning/executors.h"

namespace gic
{

const char* strategyName(Strategy strategy)
{
  return strategy == Strategy::kOnlineReplanning ? "OR" : "NR";
}

void noteBackOff(ExecutionTracker& tracker, BackOffReason reason)
{
  tracker.result().back_offs.push_back({tracker.result().executed_actions, reason});
}

std::optional<Outcome> backOff(const Pbsto& planner, ActionPredictor& predictor, ExecutionTracker& tracker,
                               BackOffReason reason)
{
  noteBackOff(tracker, reason);
  return tracker.actions().execute(backOffControl(planner, predictor, tracker.actions().current()),
                         planner.options().pbsto.control_duration);
}

namespace
{

// Runs `body` on a tracker of the run, turning an exception into an error
// result: the tracker's destructor stops the robot on every way out. PBSTO
// polls the run's stop request between its iterations while the body runs.
template <typename Body>
RunResult guarded(Pbsto& planner, ExecutionWorld& world, const RunHooks& hooks, double time_limit, Body&& body)
{
  struct Interrupt
  {
    Pbsto& planner;
    ~Interrupt() { planner.setInterrupt(nullptr); }
  } interrupt{planner};
  planner.setInterrupt(hooks.stop_requested);
  ExecutionTracker tracker(world, planner, hooks, time_limit > 0.0 ? time_limit : planner.options().replan.time_limit);
  try
  {
    ActionPredictor predictor(planner.sharedModel(), planner.options().pbsto.freeze_margin, planner.base());
    return body(predictor, tracker);
  }
  catch (const std::exception& e)
  {
    return tracker.finish(Outcome::kError, std::string("planner failed: ") + e.what());
  }
}

}  // namespace

RunResult runOnlineReplanning(Pbsto& planner, ExecutionWorld& world, std::uint64_t seed, const RunHooks& hooks,
                              double time_limit)
{
  return guarded(planner, world, hooks, time_limit,
                 [&](ActionPredictor& predictor, ExecutionTracker& tracker)
                 { return onlineReplanning(planner, predictor, tracker, seed); });
}

RunResult runNaiveReplanning(Pbsto& planner, ExecutionWorld& world, std::uint64_t seed, const RunHooks& hooks,
                             double time_limit)
{
  return guarded(planner, world, hooks, time_limit,
                 [&](ActionPredictor& predictor, ExecutionTracker& tracker)
                 { return naiveReplanning(planner, predictor, tracker, seed); });
}

RunResult runStrategy(Strategy strategy, Pbsto& planner, ExecutionWorld& world, std::uint64_t seed,
                      const RunHooks& hooks, double time_limit)
{
  return strategy == Strategy::kOnlineReplanning ? runOnlineReplanning(planner, world, seed, hooks, time_limit)
                                                 : runNaiveReplanning(planner, world, seed, hooks, time_limit);
}

}  // namespace gic

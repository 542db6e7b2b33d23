#include "grasp_in_clutter/core/planning/run_result.h"

namespace gic
{

const char* outcomeName(Outcome outcome)
{
  switch (outcome)
  {
    case Outcome::kSucceeded: return "succeeded";
    case Outcome::kNotHeld: return "not_held";
    case Outcome::kObjectDropped: return "object_dropped";
    case Outcome::kTimedOut: return "timed_out";
    case Outcome::kStopped: return "stopped";
    case Outcome::kError: return "error";
  }
  return "?";
}

const char* backOffReasonName(BackOffReason reason)
{
  switch (reason)
  {
    case BackOffReason::kClutter: return "clutter";
    case BackOffReason::kStuck: return "stuck";
    case BackOffReason::kUnsafe: return "unsafe";
    case BackOffReason::kNotHeld: return "not_held";
  }
  return "?";
}

const char* phaseName(Phase phase)
{
  switch (phase)
  {
    case Phase::kPlanning: return "PLANNING";
    case Phase::kExecuting: return "EXECUTING";
    case Phase::kReplanning: return "REPLANNING";
    case Phase::kGrasping: return "GRASPING";
  }
  return "?";
}

}  // namespace gic

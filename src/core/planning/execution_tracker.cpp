#include "grasp_in_clutter/core/planning/execution_tracker.h"

#include <sstream>

namespace gic
{

ExecutionTracker::ExecutionTracker(ExecutionWorld& world, const Pbsto& planner, const RunHooks& hooks,
                                   double time_limit)
  : world_(world),
    planner_(planner),
    budget_(time_limit, planner.options().replan),
    hooks_(hooks),
    actions_(world, planner.model(), planner.cost(), budget_, hooks_, result_),
    planning_(planner.options(), budget_, recorder_, result_),
    grasping_(world, actions_, planner.model(), planner.cost(), planner.options().replan, result_)
{
}

bool ExecutionTracker::targetInPregrasp() const
{
  return planner_.task().graspReady(actions_.current());
}

std::optional<RunResult> ExecutionTracker::grasp()
{
  report(Phase::kGrasping, 0.0, 0.0);
  if (auto end = grasping_.attempt()) return finish(end->outcome, end->message);
  return std::nullopt;
}

RunResult ExecutionTracker::finish(Outcome outcome, std::string message)
{
  world_.stop();
  result_.outcome = outcome;
  // An error keeps the message of the fault that caused it.
  if (result_.message.empty() || outcome != Outcome::kError) result_.message = messageFor(outcome, std::move(message));
  const auto& closing = grasping_.closingTerminal();
  result_.execution_cost += closing ? *closing : planner_.cost().terminal(actions_.current());
  // The paper's elapsed time: from the first move, so without the initial plan.
  result_.planning_charged_s = budget_.planning();
  result_.planning_waited_s = budget_.planning() - result_.initial_plan_charged_s;
  result_.planning_overlapped_s = budget_.overlapped();
  result_.elapsed_s = budget_.elapsed() - result_.initial_plan_charged_s;
  result_.elapsed_papers_s = budget_.papersElapsedAfterInitialPlan();
  return result_;
}

std::string ExecutionTracker::messageFor(Outcome outcome, std::string message) const
{
  std::ostringstream m;
  if (outcome == Outcome::kObjectDropped)
  {
    m << "dropped off the table:";
    for (const auto& name : result_.dropped) m << " " << name;
    return m.str();
  }
  if (outcome == Outcome::kTimedOut)
  {
    m << "the time limit of " << budget_.limit() << " s ran out";
    return m.str();
  }
  if (outcome == Outcome::kStopped && message.empty()) return "stopped on request";
  return message;
}

}  // namespace gic

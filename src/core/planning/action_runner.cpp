#include "grasp_in_clutter/core/planning/action_runner.h"

namespace gic
{

ActionRunner::ActionRunner(ExecutionWorld& world, const WorldModel& model, const CostModel& cost, RunBudget& budget,
                           const RunHooks& hooks, RunResult& result)
  : world_(world), model_(model), cost_(cost), budget_(budget), hooks_(hooks), result_(result)
{
}

const WorldState& ActionRunner::observe()
{
  current_ = world_.observe();
  return current_;
}

std::optional<Outcome> ActionRunner::checkBudget() const
{
  if (hooks_.stop_requested && hooks_.stop_requested()) return Outcome::kStopped;
  if (budget_.runOut()) return Outcome::kTimedOut;
  return std::nullopt;
}

// Runs `act` (the world applying a control for `duration`) and observes; an
// outcome if the run ends here.
template <typename Act>
std::optional<Outcome> ActionRunner::runPart(Act&& act, double duration)
{
  if (auto end = checkBudget()) return end;
  std::string problem;
  if (!act(problem))
  {
    // An action cut short because a stop was asked for is a stop, not a fault.
    if (hooks_.stop_requested && hooks_.stop_requested()) return Outcome::kStopped;
    result_.message = problem;
    return Outcome::kError;
  }
  budget_.addRobotTime(duration);
  observe();
  result_.dropped = model_.objectsOffTable(current_);
  if (!result_.dropped.empty()) return Outcome::kObjectDropped;
  return std::nullopt;
}

// One whole action done: its Eq. (2) running cost from the state it began in.
void ActionRunner::endAction(const Control& u, const WorldState& before)
{
  ++result_.executed_actions;
  result_.execution_cost += cost_.step(previous_control_, u, before, current_);
  previous_control_ = u;
  if (hooks_.on_step) hooks_.on_step(u, current_);
}

std::optional<Outcome> ActionRunner::execute(const Control& u, double duration)
{
  const WorldState before = current_;
  const auto act = [&](std::string& problem) { return world_.execute(u, duration, problem); };
  const std::optional<Outcome> end = runPart(act, duration);
  if (!end || *end == Outcome::kObjectDropped) endAction(u, before);  // a whole action, maybe dropping
  return end;
}

std::optional<Outcome> ActionRunner::executeToLead(const Control& u, double duration, double lead, double window)
{
  lead_start_ = current_;
  lead_control_ = u;
  lead_duration_ = duration;
  const auto dropped = [&](std::optional<Outcome> end)
  {
    if (end == Outcome::kObjectDropped) endAction(u, lead_start_);  // a whole action, dropping
    return end;
  };
  const double first = duration - lead - window;
  const auto start = [&](std::string& problem) { return world_.startAction(u, duration, first, problem); };
  if (auto end = runPart(start, first)) return dropped(end);
  before_lead_ = current_;
  const double before_lead_time = world_.actionTime();
  if (window > 0.0)
  {
    const auto on = [&](std::string& problem) { return world_.continueAction(duration - lead, problem); };
    if (auto end = runPart(on, window)) return dropped(end);
  }
  // As the world ran them: the window between the two observations, and
  // what is left of the action (the whole lead, on the robot).
  lead_window_ = world_.actionTime() - before_lead_time;
  lead_rest_ = duration - world_.actionTime();
  return std::nullopt;
}

std::optional<Outcome> ActionRunner::executeRest()
{
  const auto rest = [&](std::string& problem) { return world_.continueAction(lead_duration_, problem); };
  if (auto end = runPart(rest, lead_rest_))
  {
    if (*end == Outcome::kObjectDropped) endAction(lead_control_, lead_start_);
    return end;
  }
  endAction(lead_control_, lead_start_);
  return std::nullopt;
}

std::optional<Outcome> ActionRunner::catchUp(const Control& follow_up, double overrun)
{
  if (!world_.timeRunsWhilePlanning()) return execute(follow_up, overrun);
  budget_.addRobotTime(overrun);
  observe();
  return std::nullopt;
}

}  // namespace gic

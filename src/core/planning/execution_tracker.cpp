#include "grasp_in_clutter/core/planning/execution_tracker.h"

#include <cmath>
#include <sstream>

namespace gic
{

ExecutionTracker::ExecutionTracker(ExecutionWorld& world, const Pbsto& planner, const RunHooks& hooks,
                                   double time_limit)
  : world_(world),
    planner_(planner),
    model_(planner.model()),
    cost_(planner.cost()),
    options_(planner.options().replan),
    budget_(time_limit, options_.charge_per_rollout_action),
    hooks_(hooks),
    lead_(options_)
{
}

const WorldState& ExecutionTracker::observe()
{
  current_ = world_.observe();
  return current_;
}

std::optional<Outcome> ExecutionTracker::checkBudget()
{
  if (hooks_.stop_requested && hooks_.stop_requested()) return Outcome::kStopped;
  if (budget_.runOut()) return Outcome::kTimedOut;
  return std::nullopt;
}

// Runs `act` (the world applying a control for `duration`) and observes; an
// outcome if the run ends here.
template <typename Act>
std::optional<Outcome> ExecutionTracker::runPart(Act&& act, double duration)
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
void ExecutionTracker::endAction(const Control& u, const WorldState& before)
{
  ++result_.executed_actions;
  result_.execution_cost += cost_.step(previous_control_, u, before, current_);
  previous_control_ = u;
  if (hooks_.on_step) hooks_.on_step(u, current_);
}

std::optional<Outcome> ExecutionTracker::execute(const Control& u, double duration)
{
  const WorldState before = current_;
  const auto act = [&](std::string& problem) { return world_.execute(u, duration, problem); };
  const std::optional<Outcome> end = runPart(act, duration);
  if (!end || *end == Outcome::kObjectDropped) endAction(u, before);  // a whole action, maybe dropping
  return end;
}

std::optional<Outcome> ExecutionTracker::executeToLead(const Control& u, double duration, double lead, double window)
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

std::optional<Outcome> ExecutionTracker::executeRest()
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

std::optional<Outcome> ExecutionTracker::catchUp(const Control& follow_up, double overrun)
{
  if (!world_.timeRunsWhilePlanning()) return execute(follow_up, overrun);
  budget_.addRobotTime(overrun);
  observe();
  return std::nullopt;
}

bool ExecutionTracker::targetInPregrasp() const
{
  return planner_.task().graspReady(current_);
}

std::optional<RunResult> ExecutionTracker::grasp()
{
  report(Phase::kGrasping, 0.0, 0.0);
  // Eq. (2)'s x_n is the end of the executed controls; the closing moves the
  // target within the fingers by an amount no plan decides
  // (docs/planner.md, "Cost, Eq. (2)").
  closing_terminal_ = cost_.terminal(current_);
  const double opening_before = current_.robot[kGripperOpening];
  result_.grasped =
      world_.closeGripper(cost_.target(), Control(0.0, 0.0, 0.0, PlannerConstants::kCloseRate), PlannerConstants::kCloseDuration);
  ++grasp_attempts_;
  // An object can leave the table while the gripper closes: that is a drop.
  observe();
  const double opening_after = current_.robot[kGripperOpening];
  result_.dropped = model_.objectsOffTable(current_);
  if (!result_.dropped.empty())
  {
    result_.grasped = false;
    return finish(Outcome::kObjectDropped, "");
  }
  if (result_.grasped) return finish(Outcome::kSucceeded, "the target is in the gripper");
  if (grasp_attempts_ >= options_.grasp_attempts)
  {
    // The openings tell a gripper that closed on nothing or let go from one
    // that never moved (a command that did not reach it).
    std::ostringstream m;
    m.setf(std::ios::fixed);
    m.precision(3);
    m << "the target was in the pre-grasp region but the closed gripper does not hold it (" << grasp_attempts_
      << (grasp_attempts_ == 1 ? " attempt" : " attempts") << "; the last closing took the opening from "
      << opening_before << " m to " << opening_after << " m)";
    return finish(Outcome::kNotHeld, m.str());
  }
  closing_terminal_.reset();  // the run goes on from the re-opened gripper
  // Open again at the closing rate, long enough to reach the full opening.
  // With replan.overlap the robot never stands: it backs off slowly meanwhile
  // (PlannerConstants::kBackoffFollowSpeed), as before the fresh plan that follows.
  const double open_time = (model_.scene().robot.gripper - current_.robot[kGripperOpening]) / -PlannerConstants::kCloseRate;
  const double back = options_.overlap ? PlannerConstants::kBackoffFollowSpeed : 0.0;
  const double heading = current_.robot[kRobotRotation];
  const Control reopen(-back * std::cos(heading), -back * std::sin(heading), 0.0, -PlannerConstants::kCloseRate);
  if (auto end = execute(reopen, std::max(open_time, PlannerConstants::kCloseDuration))) return finish(*end, "");
  return std::nullopt;
}

RunResult ExecutionTracker::finish(Outcome outcome, std::string message)
{
  world_.stop();
  result_.outcome = outcome;
  if (result_.message.empty() || outcome != Outcome::kError)
  {
    if (outcome == Outcome::kObjectDropped)
    {
      std::ostringstream m;
      m << "dropped off the table:";
      for (const auto& name : result_.dropped) m << " " << name;
      message = m.str();
    }
    else if (outcome == Outcome::kTimedOut)
    {
      std::ostringstream m;
      m << "the time limit of " << budget_.limit() << " s ran out";
      message = m.str();
    }
    else if (outcome == Outcome::kStopped && message.empty())
    {
      message = "stopped on request";
    }
    result_.message = message;
  }
  result_.execution_cost += closing_terminal_ ? *closing_terminal_ : cost_.terminal(current_);
  // The paper's elapsed time: from the first move, so without the initial plan.
  result_.planning_charged_s = budget_.planning();
  result_.elapsed_s = budget_.elapsed() - result_.initial_plan_charged_s;
  return result_;
}

}  // namespace gic

#include "grasp_in_clutter/core/execution_tracker.h"

#include <cmath>
#include <sstream>

namespace gic {

const char* outcomeName(Outcome outcome) {
  switch (outcome) {
    case Outcome::kSucceeded: return "succeeded";
    case Outcome::kObjectDropped: return "object_dropped";
    case Outcome::kTimedOut: return "timed_out";
    case Outcome::kStopped: return "stopped";
    case Outcome::kError: return "error";
  }
  return "?";
}

const char* phaseName(Phase phase) {
  switch (phase) {
    case Phase::kPlanning: return "PLANNING";
    case Phase::kExecuting: return "EXECUTING";
    case Phase::kReplanning: return "REPLANNING";
    case Phase::kGrasping: return "GRASPING";
  }
  return "?";
}

ExecutionTracker::ExecutionTracker(ExecutionWorld& world, const WorldModel& planning_model,
                                   const CostModel& cost, const ReplanOptions& options,
                                   const RunHooks& hooks)
    : world_(world), model_(planning_model), cost_(cost), options_(options), hooks_(hooks) {}

const WorldState& ExecutionTracker::observe() {
  current_ = world_.observe();
  return current_;
}

void ExecutionTracker::recordPlanning(double seconds) {
  planning_s_ += seconds;
  if (!planned_once_) {
    result_.initial_plan_s = seconds;
    planned_once_ = true;
  } else {
    result_.replan_s.push_back(seconds);
    ++result_.replans;
  }
}

double ExecutionTracker::elapsed() const { return planning_s_ + robot_s_; }

std::optional<Outcome> ExecutionTracker::checkBudget() {
  if (hooks_.stop_requested && hooks_.stop_requested()) return Outcome::kStopped;
  if (elapsed() > options_.time_limit) return Outcome::kTimedOut;
  return std::nullopt;
}

std::optional<Outcome> ExecutionTracker::execute(const Control& u, double duration) {
  if (auto end = checkBudget()) return end;
  const WorldState before = current_;
  std::string problem;
  if (!world_.execute(u, duration, problem)) {
    // An action cut short because a stop was asked for is a stop, not a fault.
    if (hooks_.stop_requested && hooks_.stop_requested()) return Outcome::kStopped;
    result_.message = problem;
    return Outcome::kError;
  }
  robot_s_ += duration;
  ++result_.executed_actions;
  observe();
  result_.execution_cost += cost_.step(previous_control_, u, before, current_);
  previous_control_ = u;
  result_.dropped = model_.objectsOffTable(current_);
  if (!result_.dropped.empty()) return Outcome::kObjectDropped;
  return std::nullopt;
}

bool ExecutionTracker::targetInPregrasp() const { return model_.inPregrasp(current_, cost_.target()); }

RunResult ExecutionTracker::succeed() {
  report(Phase::kGrasping, 0.0, 0.0);
  // close_advance_speed > 0: forward along the fingers while they close, to
  // push the target against the palm (0 in config: it did not grasp more).
  const double heading = current_.robot[kRobotRotation], v = options_.close_advance_speed;
  const Control closing(v * std::cos(heading), v * std::sin(heading), 0.0, options_.close_rate);
  result_.grasped = world_.closeGripper(cost_.target(), closing, options_.close_duration);
  return finish(Outcome::kSucceeded, result_.grasped ? "the target is in the gripper"
                                                     : "the target is in the pre-grasp region "
                                                       "but the closed gripper does not hold it");
}

RunResult ExecutionTracker::finish(Outcome outcome, std::string message) {
  world_.stop();
  result_.outcome = outcome;
  if (result_.message.empty() || outcome != Outcome::kError) {
    if (outcome == Outcome::kObjectDropped) {
      std::ostringstream m;
      m << "dropped off the table:";
      for (const auto& name : result_.dropped) m << " " << name;
      message = m.str();
    } else if (outcome == Outcome::kTimedOut) {
      std::ostringstream m;
      m << "the time limit of " << options_.time_limit << " s ran out";
      message = m.str();
    } else if (outcome == Outcome::kStopped && message.empty()) {
      message = "stopped on request";
    }
    result_.message = message;
  }
  result_.execution_cost += cost_.terminal(current_);
  // The paper's elapsed time: from the first move, so without the initial plan.
  result_.elapsed_s = elapsed() - result_.initial_plan_s;
  return result_;
}

void ExecutionTracker::report(Phase phase, double predicted_cost, double deviation) {
  if (!hooks_.on_progress) return;
  Progress p;
  p.phase = phase;
  p.executed_actions = result_.executed_actions;
  p.replans = result_.replans;
  p.predicted_cost = predicted_cost;
  p.state_deviation = deviation;
  p.last_replan_s = result_.replan_s.empty() ? 0.0 : result_.replan_s.back();
  hooks_.on_progress(p);
}

}  // namespace gic

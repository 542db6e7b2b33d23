// Runs the robot's actions on the execution world: each whole, or in parts
// around the lead point for overlapped re-planning. After each part it
// observes, and ends the run on a dropped object, a fault, a stop or the time
// limit; each whole action adds its robot time to the budget and its Eq. (2)
// running cost to the run's execution cost.
#pragma once

#include <optional>
#include <string>

#include "grasp_in_clutter/core/physics/world_model.h"
#include "grasp_in_clutter/core/planning/cost.h"
#include "grasp_in_clutter/core/planning/execution_world.h"
#include "grasp_in_clutter/core/planning/run_budget.h"
#include "grasp_in_clutter/core/planning/run_result.h"

namespace gic
{

class ActionRunner
{
public:
  ActionRunner(ExecutionWorld& world, const WorldModel& model, const CostModel& cost, RunBudget& budget,
               const RunHooks& hooks, RunResult& result);

  const WorldState& observe();  // x_current, also kept as current()
  const WorldState& current() const { return current_; }
  // Before planning or acting: time limit and stop request.
  std::optional<Outcome> checkBudget() const;

  // Executes u for Delta_t and observes. Returns an outcome if the run ends
  // here (an object dropped, the world failed, time ran out, a stop).
  std::optional<Outcome> execute(const Control& u, double duration);
  // The same in parts, for overlapped re-planning: u for duration - lead,
  // observing `window` seconds before the lead point (beforeLead()) and at it
  // (current()); executeRest() runs the rest of the action and accounts the
  // whole action. leadWindow() and leadRest() are the window and the rest as
  // the world ran them (ExecutionWorld::actionTime: whole physics steps in
  // the in-process world), which the prediction must use.
  std::optional<Outcome> executeToLead(const Control& u, double duration, double lead, double window);
  std::optional<Outcome> executeRest();
  const WorldState& beforeLead() const { return before_lead_; }
  double leadWindow() const { return lead_window_; }
  double leadRest() const { return lead_rest_; }
  // What the world commands after the action's end while a late re-plan runs.
  void setFollowUp(const Control& next) { world_.setFollowUp(next); }
  // What the robot did while a plan came `overrun` seconds late: it ran
  // `follow_up` (setFollowUp). A world whose time stands still while the
  // caller plans runs it now; in one whose time runs, it already happened.
  std::optional<Outcome> catchUp(const Control& follow_up, double overrun);

private:
  template <typename Act>
  std::optional<Outcome> runPart(Act&& act, double duration);
  void endAction(const Control& u, const WorldState& before);

  ExecutionWorld& world_;
  const WorldModel& model_;
  const CostModel& cost_;
  RunBudget& budget_;
  const RunHooks& hooks_;
  RunResult& result_;
  WorldState current_;
  Control previous_control_ = Control::Zero();
  // The action begun by executeToLead: its control, the rest, its start state.
  Control lead_control_ = Control::Zero();
  double lead_rest_ = 0.0, lead_duration_ = 0.0, lead_window_ = 0.0;
  WorldState lead_start_, before_lead_;
};

}  // namespace gic

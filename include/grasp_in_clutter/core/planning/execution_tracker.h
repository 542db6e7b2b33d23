// The bookkeeping OR and NR share: executing one action and accounting its
// Eq. (2) cost on the observed states, charging the run's budget
// (run_budget.h) and recording its plans (run_recorder.h), the checks for dropped objects and success, closing the
// gripper, and the zero-velocity stop on every way out.
#pragma once

#include <algorithm>
#include <chrono>
#include <optional>
#include <string>
#include <utility>

#include "grasp_in_clutter/core/physics/world_model.h"
#include "grasp_in_clutter/core/planning/adaptive_lead.h"
#include "grasp_in_clutter/core/planning/cost.h"
#include "grasp_in_clutter/core/planning/execution_world.h"
#include "grasp_in_clutter/core/planning/pbsto.h"
#include "grasp_in_clutter/core/planning/planner_options.h"
#include "grasp_in_clutter/core/planning/run_budget.h"
#include "grasp_in_clutter/core/planning/run_recorder.h"
#include "grasp_in_clutter/core/planning/run_result.h"

namespace gic
{

class ExecutionTracker
{
public:
  // time_limit [s]: the run's budget (replan.time_limit, or a goal's own).
  ExecutionTracker(ExecutionWorld& world, const Pbsto& planner, const RunHooks& hooks, double time_limit);
  // Commands zero velocity: whatever way a run ends, the robot stops.
  ~ExecutionTracker() { world_.stop(); }

  const WorldState& observe();  // x_current, also kept as current()
  const WorldState& current() const { return current_; }

  // Times a planning call: counts it against the budget; the first call is
  // the initial plan, the others re-plans (`fresh`: a fresh plan after a
  // back-off, RunResult::replan_fresh).
  template <typename F>
  PbstoResult timePlanning(F&& plan, bool fresh = false)
  {
    const auto start = std::chrono::steady_clock::now();
    PbstoResult result = plan();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double charged = budget_.charge(wall, result);
    budget_.addPlanning(charged);
    recorder_.planned(wall, charged, result, fresh);
    recorder_.taken(result);
    return result;
  }

  // Overlapped re-planning (replan.overlap): a re-plan run while the action
  // goes on. Counted as a re-plan, but charged nothing to the budget: the
  // robot did not wait for it. Empty when it is late, i.e. when it would
  // not have been ready at the action's end: charged (or, with
  // charge_per_rollout_action 0, wall) time over `lead`; then the plan in
  // force goes on and the result is dropped.
  template <typename F>
  std::optional<PbstoResult> timeOverlappedPlanning(F&& plan, double lead)
  {
    auto [result, seconds] = runOverlapped([&](const auto&) { return plan(); }, false);
    const bool late = seconds > lead;
    lead_.record(seconds);
    result_.late_replans += late;
    if (late) return std::nullopt;
    recorder_.taken(result);
    return std::move(result);
  }

  // The lead for the next overlapped re-plan (adaptive_lead.h).
  double overlapLead() const { return lead_.lead(); }

  // Ours (replan.overlap): a fresh plan made while a back-off runs. Counted
  // as a fresh re-plan and charged nothing to the budget: the robot does not
  // wait for it. `plan(enough)` makes it, polling `enough` between PBSTO's
  // iterations (Pbsto::Enough): true once it is more than
  // feasibility.backoff_plan_overrun_max late. `overrun` [s]: how late it is
  // for the back-off's end, its charged (or wall) time over `lead`, 0 when
  // on time; the caller then catches up (catchUp) and uses it.
  template <typename F>
  PbstoResult timeOverlappedFreshPlanning(F&& plan, double lead, double& overrun)
  {
    const double overrun_max = planner_.options().feasibility.backoff_plan_overrun_max;
    auto [result, seconds] = runOverlapped(
        [&](const auto& wall)
        {
          return plan(Pbsto::Enough([&](const PbstoResult& so_far)
                                    { return overrun_max > 0.0 && budget_.charge(wall(), so_far) > lead + overrun_max; }));
        },
        true);
    overrun = std::max(0.0, seconds - lead);
    result_.late_replans += overrun > 0.0;
    recorder_.taken(result);
    return std::move(result);
  }
  // What the robot did while a plan came `overrun` seconds late: it ran
  // `follow_up` (setFollowUp). A world whose time stands still while the
  // caller plans runs it now; in one whose time runs, it already happened.
  std::optional<Outcome> catchUp(const Control& follow_up, double overrun);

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
  // Before planning or acting: time limit and stop request.
  std::optional<Outcome> checkBudget();

  // The run's goal on the observed state (GraspTask::graspReady).
  bool targetInPregrasp() const;
  // Closes the gripper. Held: the run ends kSucceeded. Not held: with
  // replan.grasp_attempts left, re-opens the gripper and returns nothing (the
  // executor backs off and plans again); otherwise the run ends kNotHeld.
  std::optional<RunResult> grasp();
  RunResult finish(Outcome outcome, std::string message);

  void report(Phase phase, double predicted_cost, double deviation) { recorder_.report(phase, predicted_cost, deviation); }
  RunResult& result() { return result_; }

private:
  template <typename Act>
  std::optional<Outcome> runPart(Act&& act, double duration);
  void endAction(const Control& u, const WorldState& before);
  // An overlapped plan, `plan(wall)` with wall() its wall time so far:
  // recorded as a re-plan charged nothing; returns it with its charged time.
  template <typename F>
  std::pair<PbstoResult, double> runOverlapped(F&& plan, bool fresh)
  {
    const auto start = std::chrono::steady_clock::now();
    const auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    PbstoResult result = plan(wall);
    const double seconds = wall();
    recorder_.plannedOverlapped(seconds, result, fresh);  // the robot did not wait: the budget is not charged
    const double charged_s = budget_.charge(seconds, result);
    return {std::move(result), charged_s};
  }

  ExecutionWorld& world_;
  const Pbsto& planner_;
  const WorldModel& model_;
  const CostModel& cost_;
  ReplanOptions options_;
  RunBudget budget_;
  RunHooks hooks_;
  RunResult result_;
  RunRecorder recorder_{result_, hooks_};
  AdaptiveLead lead_;
  WorldState current_;
  Control previous_control_ = Control::Zero();
  int grasp_attempts_ = 0;
  // c_g where the gripper began the closing the run ends in; the closing is
  // not one of the executed controls (execution_cost).
  std::optional<double> closing_terminal_;
  // The action begun by executeToLead: its control, the rest, its start state.
  Control lead_control_ = Control::Zero();
  double lead_rest_ = 0.0, lead_duration_ = 0.0, lead_window_ = 0.0;
  WorldState lead_start_, before_lead_;
};

}  // namespace gic

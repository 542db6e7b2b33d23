// Times each PBSTO call of a run and charges it: a plan the robot waits for
// to the budget, one made while the robot moves (replan.overlap) to nothing.
// Every call is recorded (run_recorder.h); the overlapped ones also feed the
// adaptive lead (adaptive_lead.h) and count as late when they would not have
// been ready at the action's end.
#pragma once

#include <algorithm>
#include <chrono>
#include <optional>
#include <utility>

#include "grasp_in_clutter/core/planning/adaptive_lead.h"
#include "grasp_in_clutter/core/planning/pbsto.h"
#include "grasp_in_clutter/core/planning/planner_options.h"
#include "grasp_in_clutter/core/planning/run_budget.h"
#include "grasp_in_clutter/core/planning/run_recorder.h"
#include "grasp_in_clutter/core/planning/run_result.h"

namespace gic
{

class PlanTimer
{
public:
  PlanTimer(const PlannerOptions& options, RunBudget& budget, RunRecorder& recorder, RunResult& result)
    : overrun_max_(options.feasibility.backoff_plan_overrun_max),
      budget_(budget),
      recorder_(recorder),
      result_(result),
      lead_(options.replan)
  {
  }

  // A plan the robot waits for, counted against the budget: the first call
  // is the initial plan, the others re-plans (`fresh`: a fresh plan after a
  // back-off, RunResult::replan_fresh).
  template <typename F>
  PbstoResult blocking(F&& plan, bool fresh = false)
  {
    const auto start = std::chrono::steady_clock::now();
    PbstoResult result = plan();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double charged = budget_.charge(wall, result);
    budget_.addPlanning(charged, result);
    recorder_.planned(wall, charged, result, fresh);
    recorder_.taken(result);
    return result;
  }

  // A re-plan run while the action goes on. Empty when it is late, i.e. when
  // it would not have been ready at the action's end: charged (or, with
  // charge_per_rollout_action 0, wall) time over `lead`; then the plan in
  // force goes on and the result is dropped.
  template <typename F>
  std::optional<PbstoResult> overlapped(F&& plan, double lead)
  {
    auto [result, seconds] = runOverlapped([&](const auto&) { return plan(); }, false);
    const bool late = seconds > lead;
    lead_.record(seconds);
    result_.late_replans += late;
    if (late) return std::nullopt;
    recorder_.taken(result);
    return std::move(result);
  }

  // Ours: `update()`, a change of the planning world that the robot waits
  // for, charged to the budget as the `rollout_actions` it reports it
  // simulated.
  template <typename F>
  auto modelUpdate(F&& update)
  {
    const auto start = std::chrono::steady_clock::now();
    auto result = update();
    budget_.addModelUpdate(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                           result.rollout_actions);
    return result;
  }

  // The lead for the next overlapped re-plan (adaptive_lead.h).
  double lead() const { return lead_.lead(); }

  // A fresh plan made while a back-off runs, counted as a fresh re-plan.
  // `plan(enough)` makes it, polling `enough` between PBSTO's iterations
  // (Pbsto::Enough): true once it is more than
  // feasibility.backoff_plan_overrun_max late.
  struct LatePlan
  {
    PbstoResult plan;
    // How late it is for the back-off's end [s]: its charged (or wall) time
    // over `lead`, 0 when on time; the caller then catches up
    // (ActionRunner::catchUp) and uses it.
    double overrun = 0.0;
  };
  template <typename F>
  LatePlan overlappedFresh(F&& plan, double lead)
  {
    auto [result, seconds] = runOverlapped(
        [&](const auto& wall)
        {
          return plan(Pbsto::Enough([&](const PbstoResult& so_far)
                                    { return overrun_max_ > 0.0 && budget_.charge(wall(), so_far) > lead + overrun_max_; }));
        },
        true);
    const double overrun = std::max(0.0, seconds - lead);
    result_.late_replans += overrun > 0.0;
    recorder_.taken(result);
    return {std::move(result), overrun};
  }

private:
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
    budget_.addOverlapped(charged_s);
    return {std::move(result), charged_s};
  }

  double overrun_max_;
  RunBudget& budget_;
  RunRecorder& recorder_;
  RunResult& result_;
  AdaptiveLead lead_;
};

}  // namespace gic

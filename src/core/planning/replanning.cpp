#include "grasp_in_clutter/core/planning/replanning.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <optional>

#include "grasp_in_clutter/core/planning/closing_turns.h"
#include "grasp_in_clutter/core/planning/execution_tracker.h"
#include "grasp_in_clutter/core/planning/fresh_start.h"
#include "grasp_in_clutter/core/planning/state_deviation.h"
#include "grasp_in_clutter/core/planning/straight_line.h"

namespace gic {

const char* strategyName(Strategy strategy) {
  return strategy == Strategy::kOnlineReplanning ? "OR" : "NR";
}

namespace {

// Ours (replan.fresh_line): line 12's candidates beside the warm start.
std::vector<std::vector<Control>> replanAlternatives(const Pbsto& planner, const WorldState& x) {
  if (!planner.options().replan.fresh_line) return {};
  return {initialLine(planner.model(), x, planner.cost().target(), planner.options())};
}

// No candidate of the last PBSTO call was safe (feasibility.reject_unsafe):
// rather than execute the least bad one, move the gripper straight back along
// its heading, as a careful operator would, and let the caller plan afresh.
// Ours (feasibility.backoff_clear_distance): farther, when another object is
// between the fingers, until the fingertips are past it.
std::optional<Outcome> backOff(const Pbsto& planner, ExecutionTracker& tracker) {
  const FeasibilityOptions& f = planner.options().feasibility;
  constexpr double kClearance = 0.01;  // m between the fingertips and the object left behind
  double distance = f.backoff_distance;
  if (f.backoff_clear_distance > 0.0) {
    const double clear = planner.model().backOffToClearFingers(tracker.current(), planner.cost().target());
    if (clear > 0.0) distance = std::max(distance, std::min(clear + kClearance, f.backoff_clear_distance));
  }
  const double dt = planner.options().pbsto.control_duration;
  const double speed = distance / dt;
  const double heading = tracker.current().robot[kRobotRotation];
  return tracker.execute(Control(-speed * std::cos(heading), -speed * std::sin(heading), 0.0, 0.0), dt);
}

// Ours (feasibility.stuck_plan_in_place): OR is stuck (stuck_replans) with
// nothing between the fingers. Backing off only takes the gripper farther
// from a target its plans already fall short of; plan afresh from here, with
// Alg. 2 line 2's iterations, as NR plans at the end of each of its plans.
bool stuckInPlace(const Pbsto& planner, const WorldState& now) {
  return planner.options().feasibility.stuck_plan_in_place &&
         planner.model().clutterBetweenFingers(now, planner.cost().target()) <= 0.0;
}

bool mustBackOff(const Pbsto& planner, const PbstoResult& plan) {
  return planner.options().feasibility.reject_unsafe && !plan.safe;
}

// Alg. 2 lines 8-10: re-plan when the plan in force (already shifted past
// the action just run) no longer ends in the goal, when x deviates from its
// prediction by more than SD_thresh, or when fewer than n_min actions are left.
bool needsReplan(const Pbsto& planner, const Trajectory& p, const WorldState& x) {
  const PlannerOptions& o = planner.options();
  return !planner.graspReady(p.states.back()) ||
         stateDeviation(p.states.front(), x) > o.replan.state_deviation_threshold ||
         static_cast<int>(p.controls.size()) < o.pbsto.min_steps;
}

// Line 11: the shifted plan and one straight step from its predicted end.
// Ours (replan.warm_start_to_goal): as many straight steps as reach the
// target from there, at most initial_actions, and the warm start at most
// twice initial_actions long (at least the one step).
std::vector<Control> warmStart(const Pbsto& planner, const Trajectory& p) {
  const PlannerOptions& o = planner.options();
  const int target = planner.cost().target();
  const double speed = o.replan.initial_speed, dt = o.pbsto.control_duration;
  int steps = 1;
  if (o.replan.warm_start_to_goal) {
    const int n = o.replan.initial_actions, shifted = static_cast<int>(p.controls.size());
    const int reach = actionsToReach(planner.model(), p.states.back(), target, speed, dt);
    steps = std::max(1, std::min({n, reach, 2 * n - shifted}));
  }
  std::vector<Control> warm = p.controls;
  for (const Control& u : straightLineControls(planner.model(), p.states.back(), target, steps, speed, dt))
    warm.push_back(u);
  return warm;
}

// Ours (feasibility.stuck_replans): after a re-plan, counts the re-plans in
// a row whose plan `p` misses the goal; true when OR should back off and plan
// afresh (the count starts again).
bool countStuck(const Pbsto& planner, const Trajectory& p, int& stuck) {
  stuck = planner.graspReady(p.states.back()) ? 0 : stuck + 1;
  const int patience = planner.options().feasibility.stuck_replans;
  if (patience <= 0 || stuck < patience) return false;
  stuck = 0;
  return true;
}

// Ours (feasibility.push_limit): the target moved with the gripper in the
// action just executed but is not in the pre-grasp region. The plan is
// pushing it, most often through a neighbour caught before the palm, and
// one-iteration re-plans only refine that push until the target reaches the
// table's far side (the timeouts of the study).
bool pushedTarget(const Pbsto& planner, const Eigen::Vector2d& target_before, const WorldState& now) {
  const double limit = planner.options().feasibility.push_limit;
  const Eigen::Vector2d moved = now.objects[planner.cost().target()].position.head<2>() - target_before;
  return limit > 0.0 && moved.norm() > limit;
}

// Ours (feasibility.clear_before_target): another object is caught between
// the fingers in line before the target. Going on, the palm pushes it into
// the target, and one-iteration re-plans from there wander (README, "Clutter
// before the target"). `backoffs` holds the states this run backed off
// from for it; when to stop backing off and go through: backOffFromClutter.
bool clutterBeforeTarget(const Pbsto& planner, const WorldState& now, std::vector<WorldState>& backoffs,
                         const FailedApproaches& failed) {
  if (!backOffFromClutter(planner.model(), planner.options(), now, planner.cost().target(), backoffs, failed))
    return false;
  backoffs.push_back(now);
  return true;
}

// Ours (replan.overlap): one action of the plan in force `p`, re-planning
// while it runs. Observes `overlap_lead` before its end, predicts the end
// (Pbsto::predict), shifts `p` (lines 5-6) and applies lines 8-10 to the
// prediction; if they ask for a re-plan, runs line 12 from the prediction
// before the rest of the action. What happened goes to `step`; an outcome
// if the run ends during the action.
struct OverlappedAction {
  std::optional<WorldState> predicted;  // the state predicted at the action's end
  std::optional<StartMotion> motion;    // and just before it (replan.velocity_window)
  std::optional<PbstoResult> replan;    // a re-plan ready at the action's end
  bool on_course = false;               // the prediction needed no re-plan
  bool late = false;                    // a re-plan was needed but would not have been ready
};

std::optional<Outcome> runOverlappedAction(Pbsto& planner, ExecutionTracker& tracker, Trajectory& p,
                                           std::uint64_t seed, std::uint64_t& call, OverlappedAction& step) {
  const ReplanOptions& o = planner.options().replan;
  const Control u0 = p.controls.front();
  if (auto end = tracker.executeToLead(u0, planner.options().pbsto.control_duration, o.overlap_lead,
                                       o.overlap_velocity_window))
    return end;
  step.predicted = planner.predict(tracker.beforeLead(), tracker.current(), tracker.leadWindow(), u0,
                                   tracker.leadRest(), &step.motion);
  p.controls.erase(p.controls.begin());  // lines 5-6, ahead of u0's end
  if (p.states.size() > 1) p.states.erase(p.states.begin());
  // If the re-plan is late, what runs on after the boundary: the plan's next
  // control, or (none left) the straight step the loop would take next.
  tracker.setFollowUp(p.controls.empty()
                          ? straightStepToward(planner.model(), *step.predicted, planner.cost().target(),
                                               o.initial_speed, planner.options().pbsto.control_duration)
                          : p.controls.front());
  step.on_course = !needsReplan(planner, p, *step.predicted);  // lines 8-10 on the prediction
  if (!step.on_course && !planner.graspReady(*step.predicted)) {
    tracker.report(Phase::kReplanning, p.cost, stateDeviation(p.states.front(), *step.predicted));
    step.replan = tracker.timeOverlappedPlanning(
        [&] {
          return planner.optimize(*step.predicted, warmStart(planner, p), o.few_iterations, seed + call++,
                                  replanAlternatives(planner, *step.predicted),
                                  step.motion ? &*step.motion : nullptr);
        },
        o.overlap_lead);
    step.late = !step.replan;
  }
  return tracker.executeRest();
}

// Ours (replan.close_turns_deg): the target is in the pre-grasp region.
// Before the gripper closes, the planning world predicts the closing where it
// is and, if that would not hold the target, after each turn about the
// target; the gripper turns to the first predicted to hold (none: it stays).
// The predictions are charged to the budget like rollouts.
std::optional<Outcome> turnForClosing(Pbsto& planner, ExecutionTracker& tracker) {
  const ReplanOptions& o = planner.options().replan;
  if (o.close_turns.empty()) return std::nullopt;
  constexpr double kStep = 0.25;                // s per control of a turn
  constexpr double kStepAngle = M_PI / 12.0;    // 15 degrees per control: 1 rad/s, 5 cm/s at the grasp point
  const double dt = planner.options().pbsto.control_duration;
  const auto start = std::chrono::steady_clock::now();
  const WorldState x = tracker.current();
  const double heading = x.robot[kRobotRotation];
  double simulated = o.close_duration;
  bool turned = false;
  std::vector<Control> turn;
  if (!planner.predictClosing(x, {}, kStep, tracker.closingControl(heading), o.close_duration)) {
    for (double angle : o.close_turns) {
      const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(angle) / kStepAngle - 1e-9)));
      turn = turnAboutObject(planner.model(), x, planner.cost().target(), angle, steps, kStep);
      simulated += steps * kStep + o.close_duration;
      if (planner.predictClosing(x, turn, kStep, tracker.closingControl(heading + angle), o.close_duration)) {
        turned = true;
        break;
      }
    }
  }
  tracker.chargePrediction(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
      static_cast<int>(std::ceil(simulated / dt - 1e-9)));
  if (!turned) return std::nullopt;
  ++tracker.result().closing_turns;
  tracker.report(Phase::kGrasping, 0.0, 0.0);
  for (const Control& u : turn)
    if (auto end = tracker.execute(u, kStep)) return end;
  return std::nullopt;
}

// Runs `body`, turning an exception into an error result: the tracker's
// destructor has already stopped the robot when this returns. PBSTO polls the
// run's stop request between its iterations while the body runs.
template <typename Body>
RunResult guarded(Pbsto& planner, const RunHooks& hooks, ExecutionTracker& tracker, Body&& body) {
  struct Interrupt {
    Pbsto& planner;
    ~Interrupt() { planner.setInterrupt(nullptr); }
  } interrupt{planner};
  planner.setInterrupt(hooks.stop_requested);
  try {
    return body();
  } catch (const std::exception& e) {
    return tracker.finish(Outcome::kError, std::string("planner failed: ") + e.what());
  }
}

}  // namespace

RunResult runOnlineReplanning(Pbsto& planner, ExecutionWorld& world, std::uint64_t seed,
                              const RunHooks& hooks) {
  const ReplanOptions& o = planner.options().replan;
  const double dt = planner.options().pbsto.control_duration;
  const int target = planner.cost().target();
  ExecutionTracker tracker(world, planner, hooks);
  return guarded(planner, hooks, tracker, [&]() -> RunResult {
    std::uint64_t call = 0;
    const WorldState& x = tracker.observe();  // line 1
    tracker.report(Phase::kPlanning, 0.0, 0.0);
    if (auto end = tracker.checkBudget()) return tracker.finish(*end, "");
    FailedApproaches failed(planner.options().approach.avoid_failed);  // ours
    PbstoResult plan = tracker.timePlanning(  // line 2
        [&] {
          FreshStart start = freshStart(planner.model(), x, target, planner.options(), false, failed);
          return planner.optimize(x, start.first, o.many_iterations, seed + call++, start.others);
        });
    Trajectory& p = plan.plan;

    bool afresh = false;  // ours: back off, then plan from a fresh straight line
    bool pushed = false;  // ours: that plan leaves the straight line out (push_limit, clear_before_target)
    int stuck = 0;        // re-plans in a row whose plan does not reach the goal
    bool stuck_here = false;  // ours: stuck with nothing caught between the fingers
    std::vector<WorldState> clears;  // the states it backed off from clutter before the target
    // Ours (feasibility.stuck_replans), after each line-12 re-plan: stuck too
    // long, plan afresh; from here when nothing is caught (stuck_plan_in_place),
    // else after a back-off.
    auto afterReplan = [&](const WorldState& now) {
      if (!countStuck(planner, p, stuck)) return;
      if (stuckInPlace(planner, now))
        stuck_here = true;
      else
        afresh = true;
    };
    // Ours: a plan from a fresh start where the gripper is (after a back-off,
    // or stuck). After a push not the straight line again (the push that
    // failed), nor (approach.avoid_failed_deg) a side that failed before.
    auto planAfresh = [&](int iterations) -> std::optional<Outcome> {
      tracker.report(Phase::kReplanning, p.cost, 0.0);
      if (auto end = tracker.checkBudget()) return end;
      const WorldState& now = tracker.current();
      FreshStart start = freshStart(planner.model(), now, target, planner.options(), pushed, failed);
      pushed = false;
      plan = tracker.timePlanning([&] {
        return planner.optimize(now, start.first, iterations, seed + call++, start.others, tracker.motion());
      }, /*fresh=*/true);
      return std::nullopt;
    };
    while (true) {  // line 3: until grasped
      if (tracker.targetInPregrasp()) {
        if (auto end = turnForClosing(planner, tracker)) return tracker.finish(*end, "");
        if (!tracker.targetInPregrasp()) continue;  // the turn moved it out: plan again
        if (auto done = tracker.grasp()) return *done;
        afresh = true;  // not held: the gripper is open again
      }
      if (stuck_here) {  // ours (feasibility.stuck_plan_in_place): nothing caught, plan afresh from here
        stuck_here = afresh = false;
        if (auto end = planAfresh(o.many_iterations)) return tracker.finish(*end, "");
        continue;
      }
      if (afresh || mustBackOff(planner, plan)) {  // ours: not held, or no safe candidate
        afresh = false;
        if (auto end = backOff(planner, tracker)) return tracker.finish(*end, "");
        if (tracker.targetInPregrasp()) continue;
        if (auto end = planAfresh(planner.options().feasibility.backoff_iterations)) return tracker.finish(*end, "");
        continue;
      }
      if (p.controls.empty())  // cannot happen after a re-plan; keeps the loop safe
        p.controls.push_back(straightStepToward(planner.model(), tracker.current(), target,
                                                o.initial_speed, dt));
      tracker.report(Phase::kExecuting, p.cost, 0.0);
      const Eigen::Vector2d target_before = tracker.current().objects[target].position.head<2>();
      // Ours (replan.overlap): re-plan from the predicted end while u0 runs.
      OverlappedAction overlap;
      if (o.overlap) {
        if (auto end = runOverlappedAction(planner, tracker, p, seed, call, overlap))
          return tracker.finish(*end, "");
      } else {
        if (auto end = tracker.execute(p.controls.front(), dt)) return tracker.finish(*end, "");  // line 4
        p.controls.erase(p.controls.begin());  // line 5
        if (p.states.size() > 1) p.states.erase(p.states.begin());  // line 6
      }
      const WorldState& now = tracker.current();  // line 7
      if (tracker.targetInPregrasp()) continue;  // grasped at the top of the loop
      const bool off_course = needsReplan(planner, p, now);  // lines 8-10
      // Ours (feasibility.clear_when_off_course): a plan on course is left to
      // push the clutter aside, as NR's open-loop plan would.
      const bool look_for_clutter = off_course || !planner.options().feasibility.clear_when_off_course;
      if (pushedTarget(planner, target_before, now) ||
          (look_for_clutter && clutterBeforeTarget(planner, now, clears, failed))) {
        failed.remember(now.robot[kRobotRotation]);  // the side that met it
        stuck = 0;  // ours: back off and plan afresh
        afresh = pushed = true;
        continue;
      }
      // Overlapped: when the prediction held (the observed end within
      // SD_thresh of it), take the re-plan made from it, or go on with the
      // plan in force if none was needed or it came late (its next control
      // runs, as on the robot). Otherwise the paper's re-plan from the
      // observed state, below.
      if (overlap.predicted && stateDeviation(*overlap.predicted, now) <= o.state_deviation_threshold) {
        if (overlap.replan) {
          plan = std::move(*overlap.replan);
          afterReplan(now);
          continue;
        }
        if (overlap.on_course || overlap.late) continue;
      }

      if (!off_course) continue;  // line 14: n <- n - 1 (the erase above)
      if (overlap.predicted) ++tracker.result().fallback_replans;
      tracker.report(Phase::kReplanning, p.cost, stateDeviation(p.states.front(), now));
      if (auto end = tracker.checkBudget()) return tracker.finish(*end, "");
      plan = tracker.timePlanning([&] {  // lines 11-12 (and ours: a fresh straight line beside the warm start)
        return planner.optimize(now, warmStart(planner, p), o.few_iterations, seed + call++,
                                replanAlternatives(planner, now), tracker.motion());
      });
      afterReplan(now);
    }
  });
}

RunResult runNaiveReplanning(Pbsto& planner, ExecutionWorld& world, std::uint64_t seed,
                             const RunHooks& hooks) {
  const ReplanOptions& o = planner.options().replan;
  const double dt = planner.options().pbsto.control_duration;
  ExecutionTracker tracker(world, planner, hooks);
  return guarded(planner, hooks, tracker, [&]() -> RunResult {
    tracker.observe();
    const int target = planner.cost().target();
    std::vector<WorldState> clears;  // the states it backed off from clutter before the target
    FailedApproaches failed(planner.options().approach.avoid_failed);  // ours
    for (std::uint64_t call = 0;; ++call) {  // line 1: until grasped
      if (tracker.targetInPregrasp()) {
        if (auto end = turnForClosing(planner, tracker)) return tracker.finish(*end, "");
        if (!tracker.targetInPregrasp()) continue;  // the turn moved it out: plan again
        if (auto done = tracker.grasp()) return *done;
        // not held: the gripper is open again; back off and plan afresh
        if (auto end = backOff(planner, tracker)) return tracker.finish(*end, "");
        continue;
      }
      if (clutterBeforeTarget(planner, tracker.current(), clears, failed)) {  // ours: back off past it first
        failed.remember(tracker.current().robot[kRobotRotation]);
        if (auto end = backOff(planner, tracker)) return tracker.finish(*end, "");
        continue;
      }
      const WorldState x = tracker.current();  // line 2
      tracker.report(call == 0 ? Phase::kPlanning : Phase::kReplanning, 0.0, 0.0);
      if (auto end = tracker.checkBudget()) return tracker.finish(*end, "");
      PbstoResult plan = tracker.timePlanning(  // lines 3-4
          [&] {
            FreshStart start = freshStart(planner.model(), x, target, planner.options(), false, failed);
            return planner.optimize(x, start.first, o.many_iterations, seed + call, start.others,
                                    tracker.motion());
          });
      if (mustBackOff(planner, plan)) {  // ours: no safe candidate; the next plan starts afresh
        if (auto end = backOff(planner, tracker)) return tracker.finish(*end, "");
        continue;
      }
      // Every rollout broke at its first step (the planning physics cannot
      // start from this state): act on one straight step rather than plan
      // again from the same state for ever.
      if (plan.plan.controls.empty())
        plan.plan.controls.push_back(straightStepToward(planner.model(), x, target, o.initial_speed, dt));
      for (const Control& u : plan.plan.controls) {  // line 5: open loop
        tracker.report(Phase::kExecuting, plan.plan.cost, 0.0);
        if (auto end = tracker.execute(u, dt)) return tracker.finish(*end, "");
      }
    }
  });
}

RunResult runStrategy(Strategy strategy, Pbsto& planner, ExecutionWorld& world,
                      std::uint64_t seed, const RunHooks& hooks) {
  return strategy == Strategy::kOnlineReplanning ? runOnlineReplanning(planner, world, seed, hooks)
                                                 : runNaiveReplanning(planner, world, seed, hooks);
}

}  // namespace gic

// Parameters of the cost (Eq. 2), PBSTO (Alg. 1), OR (Alg. 2), NR (Alg. 3)
// and the executors, read from config/planner.yaml. The paper's values are
// the defaults; the ones it leaves open are marked "ours".
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace gic {

struct CostWeights {
  double w_g = 10000.0;  // goal
  double w_phi = 1.0;    // angle relative to distance inside c_g
  double w_e = 1.0;      // edge
  double k = 1000.0;     // edge exponent [1/m]
  double w_a = 0.1;      // acceleration
  double w_d = 800.0;    // disturbance
  // Ours: the safe zone is the table shrunk by this margin on every side [m].
  double safe_zone_margin = 0.05;
  // Ours: weight of the other objects between the fingers at x_n [1/m^2]
  // (CostModel::terminal); 0 is the paper's cost.
  double w_clear = 0.0;
  // Ours: weight of the target's squared displacement over a rollout [1/m^2]
  // (CostModel::planningTerminal); 0 is the paper's cost.
  double w_target = 0.0;
  // Ours: charged for each predicted action end at which the executor would
  // back off from clutter before the target (CostModel::beforeTarget);
  // 0 is the paper's cost.
  double w_before = 0.0;
};

// How an iteration of Alg. 1 picks its new candidate (lines 10-13).
enum class PbstoUpdate {
  kBestOfK,       // the paper: the cheapest of the K samples
  // ours: the K-th rollout is the cost-weighted mean of the K - 1 noisy
  // samples (STOMP, MPPI), chosen if cheaper; rolled out in the samples'
  // batch, after them, so an iteration is still K rollouts
  kWeightedMean,
};

struct PbstoOptions {
  int samples = 8;                // K
  PbstoUpdate update = PbstoUpdate::kBestOfK;
  double weight_sharpness = 10.0;  // h in exp(-h (C - C_min) / (C_max - C_min)) (STOMP's)
  // nu = 0.008 is PBSTO's "sampling variance"; unlike the scene noise we take
  // it as a variance (std 0.0894 m/s or rad/s): measured, it beats 0.008 as a
  // standard deviation (README, "The planner", ν).
  double sampling_stddev = 0.0894;
  // Ours: the last `fine_samples` of the K samples perturb with
  // sampling_stddev * fine_scale, so that each iteration also tries small
  // corrections (a careful push near the edge) beside the bold ones. 0: the paper.
  int fine_samples = 0;
  double fine_scale = 0.1;
  // Ours: nu is scaled per component (x, y, rotation, gripper rate). The
  // gripper is not explored: it stays open on the way and closes at the end.
  Eigen::Vector4d noise_scale = Eigen::Vector4d(1.0, 1.0, 1.0, 0.0);
  // Ours: every PBSTO call lets the planning world settle this long [s] from
  // the observed state, robot still, before its rollouts start (objects of
  // the planning world's sizes overlap at observed poses). 0: the paper.
  double settle_time = 0.0;
  // Ours: with settle_time, settle only when two bodies other than the table
  // interpenetrate deeper than this [m] at the observed poses
  // (World::deepestOverlap): the planning world's own shapes overlap there.
  // Elsewhere the rollouts start from the observation itself. 0: every call.
  double settle_overlap_depth = 0.0;
  // Ours: the sampled controls' speed in the plane is at most this [m/s]
  // (their direction kept); 0: only the actuators' limits (0.5 m/s per axis),
  // the paper.
  double max_speed = 0.0;
  double cost_threshold = 500.0;  // C_thresh, ours (see Pbsto::reachesGoal)
  int min_steps = 2;              // n_min
  double control_duration = 1.0;  // Delta_t [s]
  int threads = 0;                // 0: one per core
};

struct ReplanOptions {
  int many_iterations = 50;          // ManyIter
  int few_iterations = 1;            // FewIter (OR)
  // Ours, OR: a fresh straight line from the observed state is rolled out
  // beside line 11's warm start in every re-plan and replaces it when
  // cheaper. false: the paper's line 12, the warm start alone.
  bool fresh_line = true;
  double state_deviation_threshold = 0.5;  // SD_thresh
  int initial_actions = 6;           // initial straight line
  double initial_speed = 0.04;       // m/s
  // Ours: the straight line (Alg. 2 line 2, Alg. 3 line 3, a plan afresh)
  // has as many actions as it needs to bring the grasp point to the target
  // at initial_speed, at least initial_actions: the paper's "long enough
  // control sequence". false: the paper's six actions, 24 cm, which end short
  // of a target farther away (about half the random scenes' targets).
  bool line_to_goal = false;
  // Ours, OR: line 11's warm start ends with as many straight steps as bring
  // the grasp point from the plan's predicted end to the target, at most
  // initial_actions, not one. Why: a gripper farther than the six actions'
  // 24 cm has plans that cannot reach, whose first actions are the noise
  // of samples judged only by where they end, and it wandered (5 at high:
  // a median 53 cm from the goal over 91 actions; README, "Far from the
  // target"). false: one step (the paper).
  bool warm_start_to_goal = false;
  double time_limit = 900.0;         // s of planning wall time + executed robot time
  double close_duration = 2.0;       // ours: closing the gripper at the end [s]
  double close_rate = -0.1;          // ours: opening rate while closing [m/s]
  double close_advance_speed = 0.0;  // ours: forward along the fingers while closing [m/s]
  // Ours: before closing, the planning world predicts the closing where the
  // gripper is and after turning it about the target by each of these angles
  // [rad], in order; the gripper turns to the first predicted to hold (none:
  // it closes where it is). Empty: the paper (close at once).
  std::vector<double> close_turns;
  // Ours: closings before a run ends kNotHeld; between two, the gripper
  // re-opens, backs off (feasibility.backoff_distance) and plans again.
  int grasp_attempts = 1;
  // Ours: what a PBSTO call costs the time budget. 0: its wall time (the
  // robot). > 0: this many seconds per simulated rollout action, so that a
  // study's outcomes do not depend on how busy the machine is (the value is
  // bench_planner's wall time per rollout action on this machine).
  double charge_per_rollout_action = 0.0;
  // Ours, OR (issue 10): re-plan while the action runs. At overlap_lead
  // seconds before an action ends, observe, predict the state at its end
  // (Pbsto::predict) and re-plan from that while the action goes on; a
  // re-plan that does not fit in the lead is late: the old plan's next
  // control runs and the result is dropped. false: the paper's Alg. 2, the
  // robot waiting for each re-plan.
  bool overlap = false;
  double overlap_lead = 0.3;  // s, in (0, pbsto.control_duration)
  // The prediction starts from the poses observed at the lead point and the
  // velocities of their change over this last window before it [s] (an
  // object still sliding from a knock slides on); 0: from rest.
  double overlap_velocity_window = 0.05;
  // Ours, OR and NR: every plan made from an observed state starts its
  // rollouts with the velocities of the poses' change over this last
  // window of the action just executed [s] (Pbsto::StartMotion), not from
  // rest: at no uncertainty the planning world then continues what the
  // execution world does (docs/notebook/levers.md, "Plans that start moving"). 0: from rest,
  // the paper's observed state of poses.
  double velocity_window = 0.0;
};

// Ours: what counts as "the target in the gripper" for Alg. 1 lines 2 and 8,
// Alg. 2 line 8 and the end of a run. The paper's is the pre-grasp region.
struct GoalOptions {
  // Also no other object between the fingers: closing on a neighbour beside
  // the target held nothing in the traces of the study (docs/notebook/levers.md, "What failed in the old study, and why").
  bool clear_between_fingers = false;
};

// Ours: a plan must not predict what the task forbids.
struct FeasibilityOptions {
  // A rollout that predicts an object off the table or the target toppled
  // costs +infinity (is never chosen) and stops there.
  bool reject_unsafe = false;
  // When no candidate is safe: move back along the gripper's heading by
  // this much over one action [m], then plan from a fresh straight line
  // with this many PBSTO iterations.
  double backoff_distance = 0.05;
  int backoff_iterations = 10;
  // Ours: > 0: every back-off goes farther when it must, until no other
  // object is between the fingers (WorldModel::backOffToClearFingers), at
  // most this far [m]; an object caught before the palm is then left
  // behind instead of caught again by the next approach. 0: off.
  double backoff_clear_distance = 0.0;
  // Ours, OR: after this many re-plans in a row whose plan does not reach
  // the goal, back off and plan afresh the same way (clutter caught between
  // the fingers pushes the target ahead of them for ever otherwise). 0: off.
  int stuck_replans = 0;
  // Ours, OR: when the target moves farther than this in one executed action
  // without reaching the pre-grasp region, the plan is pushing it (often
  // through a neighbour caught before the palm) rather than reaching it: back
  // off and plan afresh the same way at once [m]. 0: off.
  double push_limit = 0.0;
  // Ours: when another object is between the fingers in line before the
  // target (WorldModel::clutterBeforeObject), back off (past it, with
  // backoff_clear_distance) and plan afresh without the straight line, as
  // push_limit does; OR checks after every action, NR before every plan.
  bool clear_before_target = false;
  // At most this many such back-offs in a run, then on through the clutter
  // as without the lever (0: no limit).
  int clear_attempts = 0;
  // The target counts for that when it reaches between the fingers or to
  // within this far past the fingertips [m]: a neighbour caught at the grasp
  // point already pushes a target just ahead of the fingers, and at high
  // uncertainty the planning world's target is smaller than the true one,
  // so by its size it has not yet entered (README, "Clutter just past the
  // fingertips"). 0: the target must reach between the fingers.
  double clear_reach = 0.0;
  // The target's extent across the fingers is taken this much narrower [m]
  // for "in line" in that test (and approach.prefer_clear's): a planning
  // target drawn larger than the true one puts neighbours beside it in
  // line. At high, 1 cm left OR's slow runs with such targets as slow and
  // added drops (docs/notebook/levers.md, "A narrower target for the
  // clutter test"). 0: the planning size.
  double clear_target_margin = 0.0;
  // Once a side (a heading within approach.avoid_failed_deg) has been backed
  // off from, clutter before the target met again on that side is gone
  // through, not backed off from: the fresh plans drift back to the side
  // they were sent away from, and backing off again repeats the same state
  // (the live-locks of 41 at high and 68 at none). Measured, off by default:
  // going through brings back the pushed-target wander the back-off ends
  // (docs/notebook/levers.md, "Clutter just past the fingertips"). false: back off every time.
  bool clear_once_per_side = false;
  // > 0: a back-off from where an earlier one in the run started (the
  // gripper within this distance [m] and clear_repeat_turn [rad] of it, the
  // target within half the distance of where it was) is not taken: the
  // plan afresh led back to the same state, and backing off again would
  // repeat it until the time runs out (41 at high: 24 back-offs from the
  // same pose). The run goes on through the clutter. 0: off.
  double clear_repeat_distance = 0.0;
  double clear_repeat_turn = 0.17453292519943295;  // 10 degrees
  // Back off only when a side that the plan afresh would offer is clear
  // (approach.prefer_clear's test, fresh_start.h); when none is, backing
  // off cannot lead anywhere better and the run goes on through the
  // clutter. Why: a target flanked by neighbours whose planning shapes
  // touch it has one in line before it from almost every heading, and each
  // back-off and plan afresh came in 10-20 degrees farther round, dragging
  // the neighbour with the outer finger (78 at medium: 9 back-offs round
  // 190 degrees; docs/notebook/levers.md, "A back-off only toward a clear side"). false: back off
  // whenever clutter is before the target.
  bool clear_needs_open_side = false;
  // OR: look for clutter before the target only after an action that leaves
  // the plan in force off course (Alg. 2 lines 8-10 ask for a re-plan), as NR
  // looks only before a plan. A plan that still predicts the goal from the
  // observed state is pushing the neighbour aside on its way in: NR, open
  // loop, went through with it where OR, backing off after every action,
  // circled the target (78 at medium: NR 4 s, OR 87 s; README, "Clutter
  // before the target, only off course"). false: after every action.
  bool clear_when_off_course = false;
  // OR, stuck_replans: when nothing is between the fingers, plan afresh
  // where the gripper is, with replan.many_iterations, instead of backing
  // off. The plans that fall short are timid ones (the 50-iteration plan of
  // 84 at medium ends 16 cm short, cost 275, rather than push through the
  // clutter), and backing off from them only adds distance (there: three
  // back-offs, 32 actions; NR, planning afresh at the end of each plan,
  // took 20). false: back off every time.
  bool stuck_plan_in_place = false;
};

// Ours: robust rollouts. The best few candidates of each iteration are also
// rolled out in `worlds` planning worlds drawn around the estimate with the
// uncertainty level's own noise (shape, mass, friction); a candidate's cost
// is the mean (or the worst) over those and the nominal world, and +infinity
// if it is unsafe or breaks in any. 0 worlds: off (the paper).
struct RobustOptions {
  int worlds = 0;
  int candidates = 2;        // re-scored per iteration, the cheapest first
  bool worst_case = false;   // false: the mean
};

// Ours: more initial sequences than the paper's one straight line (Alg. 2
// line 2, Alg. 3 line 3, and a plan made afresh after backing off). Each
// angle adds an approach that arrives with the gripper turned by it from the
// straight line (approach_paths.h); PBSTO rolls them out beside the straight
// line at line 1 and starts from the cheapest. Empty: the paper.
struct ApproachOptions {
  std::vector<double> angles;  // [rad]
  double via_distance = 0.10;  // [m] behind the goal pose, on the final heading
  // [rad] a plan made afresh leaves out the sequences arriving this close to
  // a heading at which the run backed off from clutter before the target or
  // a pushed target; all left out: it goes through the clutter from then on
  // (fresh_start.h). 0: off.
  double avoid_failed = 0.0;
  // Once the run has backed off from clutter before the target, a plan made
  // afresh leaves out the sides whose goal pose, with nothing moved, already
  // has another object in line before the target; none clear: as without.
  bool prefer_clear = false;
  // prefer_clear's test covers the approach's last straight stretch, every
  // centimetre from where the target comes within feasibility.clear_reach
  // of the fingertips to the goal pose, not the goal pose alone. Why: at the
  // goal pose the target sits at the grasp point, 4 cm from the palm, so a
  // neighbour is almost never before it there; the back-offs are met on
  // the way in. false: the goal pose only.
  bool clear_along_approach = false;
};

struct PlannerOptions {
  CostWeights cost;
  ApproachOptions approach;
  GoalOptions goal;
  FeasibilityOptions feasibility;
  RobustOptions robust;
  PbstoOptions pbsto;
  ReplanOptions replan;
};

// Throws InputError naming the file and the field.
PlannerOptions loadPlannerOptions(const std::string& path);

}  // namespace gic

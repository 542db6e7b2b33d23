// Parameters of the cost (Eq. 2), PBSTO (Alg. 1), OR (Alg. 2), NR (Alg. 3)
// and the executors. The defaults here are the shipped planner, in this one
// place: config/planner.yaml only sets what a user tunes (every key optional)
// and config/planner_paper.yaml switches our levers off to give the paper's
// algorithm. "Ours" marks a value or a lever the paper does not give; what
// each lever buys is in docs/notebook/levers.md.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

namespace gic
{

// The config files give angles in degrees.
inline double radians(double degrees)
{
  return degrees * M_PI / 180.0;
}

struct CostWeights
{
  double w_g = 10000.0;  // goal
  double w_phi = 1.0;    // angle relative to distance inside c_g
  double w_e = 1.0;      // edge
  double k = 1000.0;     // edge exponent [1/m]
  double w_a = 0.1;      // acceleration
  double w_d = 800.0;    // disturbance
  // Ours: the safe zone is the table shrunk by this margin on every side [m].
  double safe_zone_margin = 0.05;
  // Ours (lever): weight of the other objects between the fingers at x_n
  // [1/m^2] (CostModel::planningTerminal). 0: the paper's cost.
  double w_clear = 100000.0;
  // Ours (lever): weight of the target's squared displacement over a rollout
  // [1/m^2] (CostModel::planningTerminal). 0: the paper's cost.
  double w_target = 10000.0;
};

// How an iteration of Alg. 1 picks its new candidate (lines 10-13).
enum class PbstoUpdate
{
  kBestOfK,  // the paper: the cheapest of the K samples
  // Ours (lever): the K-th rollout is the cost-weighted mean of the K - 1
  // noisy samples (STOMP, MPPI), chosen if cheaper.
  kWeightedMean,
};

struct PbstoOptions
{
  int samples = 8;  // K
  PbstoUpdate update = PbstoUpdate::kWeightedMean;
  double weight_sharpness = 10.0;  // h in exp(-h (C - C_min) / (C_max - C_min)) (STOMP's)
  // nu = 0.008 is the paper's "sampling variance"; we read it as a variance
  // (std 0.0894 m/s or rad/s): measured, it beats 0.008 as a standard
  // deviation (docs/planner.md, "ν, the sampling noise").
  double sampling_stddev = 0.0894;
  // Ours: nu is scaled per component (x, y, rotation, gripper rate). The
  // gripper is not explored: it stays open on the way and closes at the end.
  Eigen::Vector4d noise_scale = Eigen::Vector4d(1.0, 1.0, 1.0, 0.0);
  double cost_threshold = 500.0;  // C_thresh, ours (see Pbsto::reachesGoal)
  int min_steps = 2;              // n_min
  double control_duration = 1.0;  // Delta_t [s]
  int threads = 0;                // 0: one per core; results do not depend on it
  // Ours (lever): a rollout freezes the objects farther than this from every
  // moving body [m] and wakes them as one comes near (frozen_objects.h):
  // the same prediction for less physics. 0: every object simulated.
  double freeze_margin = 0.03;
};

struct ReplanOptions
{
  int many_iterations = 50;  // ManyIter
  int few_iterations = 1;    // FewIter (OR)
  // Ours (lever), OR: a fresh straight line from the observed state is rolled
  // out beside line 11's warm start and replaces it when cheaper. false: the
  // paper's line 12, the warm start alone.
  bool fresh_line = true;
  double state_deviation_threshold = 0.5;  // SD_thresh
  int initial_actions = 6;                 // the initial straight line
  double initial_speed = 0.04;             // m/s
  double time_limit = 900.0;               // s of planning (as charged) + executed robot time
  double close_duration = 2.0;             // ours: closing the gripper at the end [s]
  double close_rate = -0.1;                // ours: opening rate while closing [m/s]
  // Ours (lever): closings before a run ends kNotHeld; between two, the
  // gripper re-opens, backs off and plans again. 1: the paper.
  int grasp_attempts = 2;
  // Ours: what a PBSTO call costs the time budget. 0: its wall time (the
  // robot; the planner nodelet always uses 0). > 0: this many seconds per
  // simulated rollout action, so that a study's outcomes do not depend on
  // how busy the machine is.
  double charge_per_rollout_action = 0.0015;
  // Ours, OR: re-plan while the action runs. At overlap_lead seconds before
  // an action ends, observe, predict the state at its end (Pbsto::predict)
  // and re-plan from that while the action goes on; a re-plan that does not
  // fit in the lead is late: the old plan's next control runs and the
  // result is dropped. false: the paper's Alg. 2, the robot waiting for each
  // re-plan (the study's setting; the ROS stack turns it on).
  bool overlap = false;
  double overlap_lead = 0.3;  // s, in (0, pbsto.control_duration); the least lead with the factor below
  // The lead follows the recent re-plan times (adaptive_lead.h): this many
  // times their 95th percentile, at most overlap_lead_max [s]. 0: fixed.
  double overlap_lead_factor = 2.0;
  double overlap_lead_max = 0.6;
  // The prediction starts from the poses observed at the lead point and the
  // velocities of their change over this last window before it [s]; 0: from rest.
  double overlap_velocity_window = 0.05;
};

// Ours: a plan must not predict what the task forbids, and the executor
// backs off from states that lead nowhere.
struct FeasibilityOptions
{
  // Lever: a rollout that predicts an object off the table or the target
  // toppled costs +infinity (is never chosen) and stops there. When no
  // candidate is safe, the executor backs off (below) and plans afresh.
  bool reject_unsafe = true;
  // A back-off moves back along the gripper's heading by this much over one
  // action [m]; the plan afresh runs this many PBSTO iterations.
  double backoff_distance = 0.05;
  int backoff_iterations = 10;
  // With replan.overlap, a fresh plan not ready at the back-off's end: the
  // robot goes on backing off this slowly until it is [m/s], rather than
  // stand still.
  double backoff_follow_speed = 0.02;
  // With replan.overlap, a fresh plan that is this late for the back-off's
  // end [s] (charged, or wall, time) stops iterating and is taken as it is,
  // so that the slow back-off does not run into the ROS planner's
  // ~coast_limit (2 s), which stops the robot. 0: no limit.
  double backoff_plan_overrun_max = 1.0;
  // Lever: > 0, a back-off goes farther when it must, until no other object
  // is between the fingers (WorldModel::backOffToClearFingers), at most this
  // far [m], so that an object caught before the palm is left behind.
  double backoff_clear_distance = 0.15;
  // Lever, OR: after this many re-plans in a row whose plan does not reach
  // the goal, back off and plan afresh. 0: off.
  int stuck_replans = 10;
  // Lever: when another object is between the fingers in line before the
  // target (WorldModel::clutterBeforeObject), back off past it and plan
  // afresh without the straight line; OR checks after every action, NR
  // before every plan.
  bool clear_before_target = true;
  // The target counts for that when it reaches between the fingers or to
  // within this far past the fingertips [m]. 0: it must be between them.
  double clear_reach = 0.03;
};

// Ours (lever): more initial sequences than the paper's one straight line
// (Alg. 2 line 2, Alg. 3 line 3, and a plan made afresh after backing off).
// Each angle adds an approach that arrives with the gripper turned by it from
// the straight line (approach_paths.h); PBSTO rolls them out beside the
// straight line at line 1 and starts from the cheapest. Empty: the paper.
struct ApproachOptions
{
  std::vector<double> angles = {radians(-30), radians(30), radians(-60), radians(60)};
  double via_distance = 0.10;  // [m] behind the goal pose, on the final heading
  // Lever [rad]: a plan made afresh leaves out the sequences arriving this
  // close to a heading at which the run backed off from clutter before the
  // target; all left out: it goes through the clutter from then on
  // (fresh_start.h). 0: off.
  double avoid_failed = radians(20);
  // Lever: once the run has backed off from clutter before the target, a
  // plan made afresh leaves out the sides whose goal pose, with nothing
  // moved, already has another object in line before the target; none
  // clear: as without.
  bool prefer_clear = true;
};

// Lever: robust rollouts. The best few candidates of each iteration are also
// rolled out in `worlds` planning worlds drawn around the estimate with the
// uncertainty level's own noise (shape, mass, friction); a candidate's cost
// is the mean over those and the nominal world, +infinity if it is unsafe
// or breaks in any. 0: off (the paper).
struct RobustOptions
{
  int worlds = 0;
  int candidates = 2;  // re-scored per iteration, the cheapest first
};

struct PlannerOptions
{
  CostWeights cost;
  RobustOptions robust;
  ApproachOptions approach;
  FeasibilityOptions feasibility;
  PbstoOptions pbsto;
  ReplanOptions replan;
};

// The shipped options with what the YAML file at `path` sets. Every key is
// optional; an unknown key or a bad value throws InputError naming the file
// and the key.
PlannerOptions loadPlannerOptions(const std::string& path);

}  // namespace gic

// The planner's settings: the cost (Eq. 2), PBSTO (Alg. 1), OR (Alg. 2), NR
// (Alg. 3) and our additions. Each setting is one line of the tables below:
// its section and member (the YAML key is section.member, in degrees where
// the kind says so), its type, its shipped default, its range and one line
// of doc. The structs, loadPlannerOptions, the settings table of
// docs/planner.md (plannerSettingsTable) and the tests' optionsText all come
// from these lines. config/planner.yaml sets only what a user tunes (every key
// optional) and config/planner_paper.yaml switches our levers off. "Ours"
// marks a value or a lever the paper does not give.
#pragma once

#include <cmath>
#include <string>
#include <variant>
#include <vector>

namespace gic
{

// The config files give angles in degrees.
inline double radians(double degrees)
{
  return degrees * M_PI / 180.0;
}

// How an iteration of Alg. 1 picks its new candidate (lines 10-13).
enum class PbstoUpdate
{
  kBestOfK,  // the paper: the cheapest of the K samples ("best")
  // Ours (lever): the K-th rollout is the cost-weighted mean of the K - 1
  // noisy samples (STOMP, MPPI), chosen if cheaper ("weighted").
  kWeightedMean,
};

// What values a setting takes. In the file a kDegrees or kDegreesList value
// is in degrees (its key ends in _deg); in code it is in radians.
enum class SettingKind
{
  kNumber,
  kInteger,
  kFlag,
  kDegrees,
  kDegreesList,
  kUpdate,
};

// A setting's range, in the file's unit.
struct SettingRange
{
  double low = -INFINITY, high = INFINITY;
  bool low_open = false, high_open = false;
  bool zero_allowed = true;  // false: 0 is refused even inside the range
  std::string text() const;  // "must not be negative", "must be degrees in [0, 90)", ...
  bool holds(double value) const;
};

inline SettingRange anyValue() { return {}; }
inline SettingRange nonNegative() { return {0.0, INFINITY, false, false, true}; }
inline SettingRange positive() { return {0.0, INFINITY, true, false, true}; }
inline SettingRange atLeast(int least) { return {double(least), INFINITY, false, false, true}; }
inline SettingRange degreesIn(double low, double high) { return {low, high, false, true, true}; }
inline SettingRange turnedDegrees() { return {-90.0, 90.0, true, true, false}; }

// X(section, kind, type, member, default, range, doc)
#define GIC_COST_SETTINGS(X)                                                                                       \
  X(cost, kNumber, double, w_g, 10000.0, nonNegative(), "weight of the goal term c_g")                           \
  X(cost, kNumber, double, w_phi, 1.0, nonNegative(), "weight of the angle against the distance inside c_g")     \
  X(cost, kNumber, double, w_e, 1.0, nonNegative(), "weight of the edge term c_e")                               \
  X(cost, kNumber, double, k, 1000.0, nonNegative(), "exponent of c_e [1/m]")                                    \
  X(cost, kNumber, double, w_a, 0.1, nonNegative(), "weight of the acceleration term c_a")                       \
  X(cost, kNumber, double, w_d, 800.0, nonNegative(), "weight of the disturbance term c_d")                      \
  X(cost, kNumber, double, safe_zone_margin, 0.05, nonNegative(),                                                 \
    "ours: the safe zone is the table shrunk by this on every side [m]")                                         \
  X(cost, kNumber, double, w_clear, 100000.0, nonNegative(),                                                      \
    "ours (lever): other objects between the fingers at x_n [1/m^2]; 0: the paper's cost")                       \
  X(cost, kNumber, double, w_detour, 3.0, nonNegative(),                                                          \
    "ours (lever): c_g's distance goes round clutter, each metre crossed costing this many more; 0: the paper's")

#define GIC_APPROACH_SETTINGS(X)                                                                                   \
  X(approach, kDegreesList, std::vector<double>, angles,                                                          \
    (std::vector<double>{radians(-30), radians(30), radians(-60), radians(60)}), turnedDegrees(),                 \
    "ours (lever): approaches arriving turned by these from the straight line, rolled out beside it; "           \
    "[]: the paper's one line")                                                                                   \
  X(approach, kDegrees, double, avoid_failed, radians(20), degreesIn(0, 90),                                      \
    "ours (lever): a plan afresh leaves out approaches this close to a side that met clutter; 0: off")

#define GIC_FEASIBILITY_SETTINGS(X)                                                                                \
  X(feasibility, kFlag, bool, reject_unsafe, true, anyValue(),                                                    \
    "ours (lever): a rollout predicting a drop or a toppled target costs +infinity; none safe: back off")        \
  X(feasibility, kNumber, double, backoff_distance, 0.05, nonNegative(),                                          \
    "ours: a back-off moves back along the heading this far over one action [m]")                                \
  X(feasibility, kInteger, int, backoff_iterations, 5, atLeast(0), "ours: PBSTO iterations of a plan afresh")     \
  X(feasibility, kNumber, double, backoff_plan_overrun_max, 1.0, nonNegative(),                                   \
    "ours, overlapped: a fresh plan this late for its back-off's end [s] stops iterating; 0: no limit")          \
  X(feasibility, kNumber, double, backoff_clear_distance, 0.15, nonNegative(),                                    \
    "ours (lever): a back-off goes on until no object is between the fingers, at most this far [m]; 0: off")     \
  X(feasibility, kInteger, int, stuck_replans, 10, atLeast(0),                                                     \
    "ours (lever), OR: back off after this many re-plans in a row that miss the goal; 0: off")                  \
  X(feasibility, kFlag, bool, clear_before_target, true, anyValue(),                                              \
    "ours (lever): back off past an object between the fingers before the target, and plan afresh")

#define GIC_PBSTO_SETTINGS(X)                                                                                      \
  X(pbsto, kInteger, int, samples, 8, atLeast(1), "K: noisy control sequences rolled out each iteration")         \
  X(pbsto, kUpdate, PbstoUpdate, update, PbstoUpdate::kWeightedMean, anyValue(),                                  \
    "best (the paper's lines 10-13) or weighted (ours, lever: the cost-weighted mean competes)")                 \
  X(pbsto, kNumber, double, sampling_stddev, 0.0894, nonNegative(),                                               \
    "nu = 0.008 read as a variance: the samples' standard deviation [m/s, rad/s]")                               \
  X(pbsto, kNumber, double, cost_threshold, 500.0, nonNegative(), "C_thresh: a plan below it reaches the goal")   \
  X(pbsto, kInteger, int, min_steps, 2, atLeast(1), "n_min: the fewest actions of a plan")                        \
  X(pbsto, kNumber, double, control_duration, 1.0, positive(), "Delta_t: one action [s]")                          \
  X(pbsto, kNumber, double, freeze_margin, 0.03, nonNegative(),                                                   \
    "ours (lever): a rollout freezes objects farther than this from every moving body [m]; 0: none")

#define GIC_REPLAN_SETTINGS(X)                                                                                     \
  X(replan, kInteger, int, many_iterations, 50, atLeast(0), "ManyIter: PBSTO iterations of the initial plan")     \
  X(replan, kInteger, int, few_iterations, 1, atLeast(0), "FewIter: PBSTO iterations of each OR re-plan")         \
  X(replan, kFlag, bool, fresh_line, true, anyValue(),                                                            \
    "ours (lever), OR: a fresh straight line from the observed state competes with line 11's warm start")        \
  X(replan, kNumber, double, state_deviation_threshold, 0.5, nonNegative(), "SD_thresh: OR plans afresh beyond it") \
  X(replan, kInteger, int, initial_actions, 6, atLeast(1), "actions of the initial straight line")                 \
  X(replan, kNumber, double, initial_speed, 0.04, positive(), "speed of the initial straight line [m/s]")           \
  X(replan, kNumber, double, time_limit, 900.0, positive(), "planning (as charged) plus robot time of a run [s]")   \
  X(replan, kInteger, int, grasp_attempts, 2, atLeast(1),                                                          \
    "ours (lever): closings before NOT_HELD, re-opening and backing off between; 1: the paper")                  \
  X(replan, kNumber, double, size_growth, 0.02, nonNegative(),                                                 \
    "ours (lever), blocking OR: an object that moved more than predicted grows until its face moves by the "  \
    "motion missed, at most this side growth per action [m]; 0: the paper's fixed planning world")           \
  X(replan, kNumber, double, charge_per_rollout_action, 0.0015, nonNegative(),                                    \
    "ours: a PBSTO call costs the budget this per rollout action [s]; 0: its wall time (the robot)")             \
  X(replan, kFlag, bool, charge_papers_times, false, anyValue(),                                                  \
    "a PBSTO call costs the paper's mean instead: 28 s a plan, 0.4 s an update of few_iterations (Sec. V)")      \
  X(replan, kFlag, bool, overlap, false, anyValue(),                                                              \
    "ours, OR: re-plan while the action runs, from its predicted end; false: the paper's blocking Alg. 2")       \
  X(replan, kNumber, double, overlap_lead, 0.3, positive(),                                                        \
    "s before an action's end its overlapped re-plan starts, the least lead")                                    \
  X(replan, kNumber, double, overlap_lead_factor, 2.0, nonNegative(),                                              \
    "the lead is this times the recent re-plans' p95; 0: fixed at overlap_lead")                                 \
  X(replan, kNumber, double, overlap_lead_max, 0.6, positive(), "the most lead [s]")

// Fixed choices of ours, not worth a setting: each was measured or reasoned
// once (docs/planner.md) and no study varies it.
struct PlannerConstants
{
  static constexpr double kWeightSharpness = 10.0;  // h in exp(-h (C - C_min) / (C_max - C_min)), STOMP's
  // nu is scaled per component (x, y, rotation, gripper rate): the gripper is
  // not explored, it stays open on the way and closes at the end.
  static constexpr double kNoiseScale[4] = {1.0, 1.0, 1.0, 0.0};
  static constexpr double kCloseDuration = 2.0;  // closing the gripper at the end [s]
  static constexpr double kCloseRate = -0.1;     // the opening's rate while closing [m/s]
  // An approach's via point lies this far behind the goal pose, on its final heading [m].
  static constexpr double kViaDistance = 0.10;
  // The target counts as reached, for clutter before it, when it is between
  // the fingers or within this far past the fingertips [m].
  static constexpr double kClearReach = 0.03;
  // Overlapped: a fresh plan not ready at its back-off's end, the robot backs
  // off on this slowly until it is [m/s], rather than stand still.
  static constexpr double kBackoffFollowSpeed = 0.02;
  // Overlapped: the prediction from the lead point starts from the observed
  // poses and the velocities of their change over this last window [s].
  static constexpr double kOverlapVelocityWindow = 0.05;
};

#define GIC_DECLARE_SETTING(section, kind, type, member, value, range, doc) type member = value;

struct CostWeights
{
  GIC_COST_SETTINGS(GIC_DECLARE_SETTING)
};

struct ApproachOptions
{
  GIC_APPROACH_SETTINGS(GIC_DECLARE_SETTING)
};

// Ours: a plan must not predict what the task forbids, and the executor
// backs off from states that lead nowhere.
struct FeasibilityOptions
{
  GIC_FEASIBILITY_SETTINGS(GIC_DECLARE_SETTING)
};

struct PbstoOptions
{
  GIC_PBSTO_SETTINGS(GIC_DECLARE_SETTING)
  // Not a setting: how many rollout threads this machine gives the planner
  // (experiment --threads, the planner nodelet's ~threads); 0: one per core.
  // Results do not depend on it.
  int threads = 0;
};

struct ReplanOptions
{
  GIC_REPLAN_SETTINGS(GIC_DECLARE_SETTING)
};

#undef GIC_DECLARE_SETTING

struct PlannerOptions
{
  CostWeights cost;
  ApproachOptions approach;
  FeasibilityOptions feasibility;
  PbstoOptions pbsto;
  ReplanOptions replan;
};

// One row of the settings table, with where the value lives.
struct PlannerSetting
{
  std::string section, member;
  SettingKind kind;
  SettingRange range;
  std::string doc;
  // The value in `o`: a pointer of the kind's type.
  std::variant<double*, int*, bool*, std::vector<double>*, PbstoUpdate*> (*in)(PlannerOptions& o);
  std::string key() const;  // section.member, with _deg for the degree kinds
};

// Every setting, in the tables' order.
const std::vector<PlannerSetting>& plannerSettings();

// A setting's value in `o` as the file writes it ("8", "true", "[-30, 30]",
// "weighted"; degrees for the degree kinds).
std::string settingText(const PlannerSetting& s, const PlannerOptions& o);

// docs/planner.md's settings table: key, default, range, doc.
std::string plannerSettingsTable();

// `base` with what the YAML file at `path` sets. Every key is optional; an
// unknown key or a bad value throws InputError naming the file and the key.
PlannerOptions loadPlannerOptions(const std::string& path, const PlannerOptions& base = PlannerOptions{});

}  // namespace gic

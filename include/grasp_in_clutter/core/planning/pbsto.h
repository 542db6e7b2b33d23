// PBSTO, Alg. 1 of the paper: K noisy copies of the control sequence rolled
// out in parallel in MuJoCo from x_0, the cheapest kept if it lowers the
// cost, until the cost falls below C_thresh or the iterations run out.
//
// Built once per planning model: the thread pool, one World (mjData) per
// worker and the sample buffers live as long as the Pbsto object, so an
// iteration creates no thread, model or data. Results depend only on the
// inputs and the seed, never on the number of threads or the order in which
// the pool runs the rollouts: sample k of iteration i draws its noise from
// its own generator seeded by (seed, i, k).
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "grasp_in_clutter/core/base/robot_config.h"
#include "grasp_in_clutter/core/physics/world.h"
#include "grasp_in_clutter/core/planning/cost.h"
#include "grasp_in_clutter/core/planning/grasp_task.h"
#include "grasp_in_clutter/core/planning/planner_options.h"
#include "grasp_in_clutter/core/planning/thread_pool.h"

namespace gic
{

struct Trajectory
{
  std::vector<Control> controls;                          // u_{0:n-1}
  std::vector<WorldState> states;                         // x_{0:n} as the planning world predicts them
  double cost = std::numeric_limits<double>::infinity();  // Eq. (2)
  bool stable = true;                                     // false: the physics went wrong; never chosen
  std::string problem;                                    // what went wrong, when !stable
  // With feasibility.reject_unsafe: false when it predicts an object off the
  // table or the target toppled (cost +infinity; never chosen).
  bool safe = true;
};

struct PbstoResult
{
  Trajectory plan;
  int iterations = 0;            // iterations run (the while loop of lines 2-13)
  int iteration_limit = 0;       // the most it was asked for (ManyIter, FewIter, ...)
  bool below_threshold = false;  // the plan reaches the goal (reachesGoal)
  bool safe = true;              // the plan is stable and safe (no candidate was, if false)
  bool cut_short = false;        // returned by lines 8-9
  bool interrupted = false;      // the interrupt stopped it early
  int unstable_rollouts = 0;     // discarded because the physics broke
  int rollouts = 0;              // trajectories rolled out (line 1's and the samples)
  int rollout_actions = 0;       // actions simulated over all rollouts: the work done
  std::string last_problem;      // the last such rollout's problem
};

class Pbsto
{
public:
  // base (ours): the base controller's limits the plans will be executed
  // through (config/robot.yaml), applied in every rollout as the robot
  // applies them (World::limitCommandsAsTheBase); nullopt: the commands as
  // they are, the paper's planning world.
  Pbsto(std::shared_ptr<const WorldModel> planning_model, const PlannerOptions& options, int target,
        std::optional<BaseConfig> base = std::nullopt);

  // Alg. 1. x0: the state to plan from (velocities zero); initial: u_{0:n-1}.
  // alternatives (ours, may be empty): more initial sequences rolled out
  // beside the first in line 1; the cheapest of them all is the candidate.
  // OR's re-plans pass a fresh straight line here, so that a warm start that
  // has gone stale (the target pushed away) is not refined for ever; initial
  // plans pass the approach paths (approach_paths.h).
  // enough (ours, may be empty): polled between iterations with the result
  // so far; true ends the optimisation there with the best plan so far
  // (`interrupted`), as the interrupt does: a plan that would come too late.
  using Enough = std::function<bool(const PbstoResult& so_far)>;
  PbstoResult optimize(const WorldState& x0, const std::vector<Control>& initial, int max_iterations,
                       std::uint64_t seed, const std::vector<std::vector<Control>>& alternatives = {},
                       const Enough& enough = {});

  // Rolls out trajectory.controls from `start` in `world` and fills its
  // states and cost. With cut_at_threshold, stops at the first t >= n_min
  // whose (u_{0:t}, x_{0:t+1}) reaches the goal and truncates (Alg. 1 line 8).
  // Returns whether it was cut short.
  bool rollout(World& world, const Snapshot& start, Trajectory& trajectory, bool cut_at_threshold) const;

  // "Cost <= C_thresh implying success" (lines 2 and 8). Ours: the cost alone
  // cannot say that the target is in the gripper (w_phi phi^2 outweighs d^2
  // and the running terms add up on the way), so success also needs the
  // target in the pre-grasp region of the predicted state.
  bool reachesGoal(const WorldState& final_state, double cost) const;
  bool reachesGoal(const Trajectory& trajectory) const;

  // Polled between iterations: when it returns true, optimize() returns the
  // best plan so far at once (a preempted goal must not wait for 50 iterations).
  void setInterrupt(std::function<bool()> interrupt) { interrupt_ = std::move(interrupt); }

  // Another goal on the same planning world. The threads and the per-worker
  // mjData stay, so that a node serving many goals on one scene allocates
  // them once (as mujoco_mpc's agent keeps its planner), not once per goal.
  void setTarget(int target);
  // The same scene with other object sizes (size_growth.h), from the next
  // optimize() on: the workers' mjData are made again. Never while
  // optimize() runs (OR calls it between actions, on its own thread).
  void setModel(std::shared_ptr<const WorldModel> model);

  const CostModel& cost() const { return cost_; }
  const WorldModel& model() const { return *model_; }
  const std::shared_ptr<const WorldModel>& sharedModel() const { return model_; }
  // The task's predicates for the current target (grasp_task.h).
  GraspTask task() const { return {*model_, cost_.target()}; }
  int threads() const { return pool_.size(); }
  const PlannerOptions& options() const { return options_; }
  const std::optional<BaseConfig>& base() const { return base_; }

private:
  // What one iteration rolls out in its parallel batch.
  struct Batch
  {
    int iteration = 0;
    int samples = 0;    // noisy samples (lines 4-7)
    int line1 = 0;      // line 1's rollouts: the initial sequence and the alternatives
    bool mean = false;  // ours: the samples' cost-weighted mean after them
  };
  void makeWorlds();  // one World per worker, freezing and the base as the options say
  Batch planBatch(int iteration, int max_iterations) const;
  void rollOut(const Batch& batch, const Snapshot& start, std::uint64_t seed, PbstoResult& result);
  void rollOutSample(int k, const Batch& batch, const Snapshot& start, std::uint64_t seed, int worker);
  void rollOutWeightedMean(const Batch& batch, const Snapshot& start, int worker);
  void countWork(const Batch& batch, PbstoResult& result) const;
  void keepCheapestOfLine1(const Batch& batch, PbstoResult& result);
  bool returnSampleAtGoal(const Batch& batch, PbstoResult& result, int& best);
  void keepCheapestSample(int best, PbstoResult& result);

  void addNoise(const std::vector<Control>& mean, std::uint64_t seed, int iteration, int sample,
                std::vector<Control>& out) const;
  // pbsto.update: weighted. The cost-weighted mean of the first `samples`
  // samples into weighted_.controls; false when none has a finite cost at full length.
  bool weightedMean(int samples);
  // The noisy samples of an iteration: K, less the weighted mean's rollout.
  int noisySamples() const;

  std::shared_ptr<const WorldModel> model_;
  PlannerOptions options_;
  std::optional<BaseConfig> base_;
  CostModel cost_;
  ThreadPool pool_;
  std::vector<std::unique_ptr<World>> worlds_;  // one per worker
  std::vector<Trajectory> samples_;             // K
  std::vector<char> cut_;                       // per sample: cut short by line 8
  std::vector<Trajectory> alternatives_;
  std::vector<Control> mean_;  // the controls the samples of an iteration perturb
  Trajectory weighted_;        // their cost-weighted mean (pbsto.update: weighted)
  bool weighted_rolled_ = false, weighted_cut_ = false;
  Control control_min_, control_max_;
  std::function<bool()> interrupt_;
};

}  // namespace gic

#include "grasp_in_clutter/core/planning/pbsto.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

#include "grasp_in_clutter/core/common/rng.h"

namespace gic
{

namespace
{

// SplitMix64 finaliser: independent seeds for (seed, iteration, sample).
std::uint64_t mix(std::uint64_t x)
{
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// The control as the base's speed caps leave it (limitTwist): a command over
// them is scaled as a whole, as the base controller scales it. The plan then
// holds what the robot will do, and noise beyond the caps, which no rollout
// could see, does not stay in a warm start to walk on.
Control withinBaseSpeed(const Control& u, const WorldState& x, const BaseConfig& base)
{
  BaseTwist twist;
  Control out = u;
  out.head<3>() =
      limitGripperVelocity(u.head<3>(), x.robot[kRobotRotation] - base.mount.yaw, base.mount, base.limits, twist, 0.0);
  return out;
}

void countRollout(const Trajectory& t, PbstoResult& result)
{
  ++result.rollouts;
  result.rollout_actions += static_cast<int>(t.states.size()) - 1;
}

}  // namespace

Pbsto::Pbsto(std::shared_ptr<const WorldModel> planning_model, const PlannerOptions& options, int target,
             std::optional<BaseConfig> base)
  : model_(std::move(planning_model)),
    options_(options),
    base_(std::move(base)),
    cost_(*model_, options.cost, target),
    pool_(options.pbsto.threads),
    samples_(options.pbsto.samples),
    cut_(options.pbsto.samples, 0)
{
  makeWorlds();
  // The robot's velocity limits (actuator ctrlrange); the opening rate is
  // split over two fingers.
  const mjtNum* range = model_->model()->actuator_ctrlrange;
  for (int j = 0; j < 3; ++j) control_min_[j] = range[2 * j], control_max_[j] = range[2 * j + 1];
  control_min_[3] = 2.0 * range[6];
  control_max_[3] = 2.0 * range[7];
}

void Pbsto::makeWorlds()
{
  worlds_.clear();
  for (int w = 0; w < pool_.size(); ++w)
  {
    worlds_.push_back(std::make_unique<World>(model_));
    if (options_.pbsto.freeze_margin > 0.0) worlds_.back()->enableFreezing(options_.pbsto.freeze_margin);
    if (base_) worlds_.back()->limitCommandsAsTheBase(base_->limits, base_->mount);
  }
}

void Pbsto::setModel(std::shared_ptr<const WorldModel> model)
{
  if (!model || model->objectCount() != model_->objectCount())
    throw std::invalid_argument("a new planning world must have the same objects");
  model_ = std::move(model);
  cost_.setModel(*model_);
  makeWorlds();
}

void Pbsto::setTarget(int target)
{
  if (target < 0 || target >= model_->objectCount())
    throw std::invalid_argument("no object " + std::to_string(target) + " in the planning world");
  cost_.setTarget(target);
}

// Lines 4-5: u_k ~ N(u, nu), within the actuators' limits. The paper leaves
// the noise's correlation over time open. Ours: the translation's noise is
// drawn for every action, the turn's once per sample and added to every
// action. A turn rate that jumps from one action to the next makes the base
// ramp at 1 rad/s^2 each time (Pbsto's base), and such plans end off the pose
// they aimed for; one offset per sample still explores turning one way or
// the other (docs/notebook/rollouts_through_the_base.md).
void Pbsto::addNoise(const std::vector<Control>& mean, std::uint64_t seed, int iteration, int sample,
                     std::vector<Control>& out) const
{
  Rng rng(mix(seed ^ mix(static_cast<std::uint64_t>(iteration) << 20 ^ sample)));
  const Control stddev = options_.pbsto.sampling_stddev * Control(PlannerConstants::kNoiseScale[0], PlannerConstants::kNoiseScale[1],
                                                                  PlannerConstants::kNoiseScale[2], PlannerConstants::kNoiseScale[3]);
  const double turn = stddev[kRobotRotation] > 0.0 ? rng.gaussian(0.0, stddev[kRobotRotation]) : 0.0;
  out.resize(mean.size());
  for (size_t t = 0; t < mean.size(); ++t)
    for (int j = 0; j < 4; ++j)
    {
      const double noise = j == kRobotRotation ? turn : stddev[j] > 0.0 ? rng.gaussian(0.0, stddev[j]) : 0.0;
      out[t][j] = std::clamp(mean[t][j] + noise, control_min_[j], control_max_[j]);
    }
}

bool Pbsto::rollout(World& world, const Snapshot& start, Trajectory& trajectory, bool cut_at_threshold) const
{
  const int n = static_cast<int>(trajectory.controls.size());
  world.restore(start);
  trajectory.states.resize(n + 1);
  world.readState(trajectory.states[0]);
  trajectory.stable = true;
  trajectory.safe = true;
  trajectory.problem.clear();
  double running = 0.0;
  Control previous = Control::Zero();  // u_t = 0 for t < 0
  // Ends the rollout after step t, keeping what was predicted up to it.
  const auto stopAfter = [&](int t, double cost)
  {
    trajectory.controls.resize(t + 1);
    trajectory.states.resize(t + 2);
    trajectory.cost = cost;
  };
  for (int t = 0; t < n; ++t)
  {
    Control& u = trajectory.controls[t];
    if (base_) u = withinBaseSpeed(u, trajectory.states[t], *base_);
    const StepResult step = world.step(u, options_.pbsto.control_duration);
    if (!step.ok)  // never chosen
    {
      trajectory.problem = step.problem;
      trajectory.stable = false;
      stopAfter(t - 1, std::numeric_limits<double>::infinity());
      return false;
    }
    world.readState(trajectory.states[t + 1]);
    if (options_.feasibility.reject_unsafe && task().forbids(trajectory.states[t + 1]))
    {
      trajectory.safe = false;  // kept to be drawn; never chosen
      stopAfter(t, std::numeric_limits<double>::infinity());
      return false;
    }
    running += cost_.step(previous, u, trajectory.states[t], trajectory.states[t + 1]);
    previous = u;
    const double total = running + cost_.planningTerminal(trajectory.states[t + 1]);
    if (cut_at_threshold && t + 1 >= options_.pbsto.min_steps && t + 1 < n &&
        reachesGoal(trajectory.states[t + 1], total))
    {
      stopAfter(t, total);  // line 8
      return true;
    }
    if (t == n - 1) trajectory.cost = total;
  }
  if (n == 0) trajectory.cost = cost_.planningTerminal(trajectory.states[0]);
  return false;
}

bool Pbsto::reachesGoal(const WorldState& final_state, double cost) const
{
  return cost <= options_.pbsto.cost_threshold && task().graspReady(final_state);
}

bool Pbsto::reachesGoal(const Trajectory& trajectory) const
{
  return trajectory.stable && !trajectory.states.empty() && reachesGoal(trajectory.states.back(), trajectory.cost);
}

int Pbsto::noisySamples() const
{
  const int K = options_.pbsto.samples;
  return options_.pbsto.update == PbstoUpdate::kWeightedMean && K >= 2 ? K - 1 : K;
}

// STOMP's weights exp(-h (C - C_min) / (C_max - C_min)) over the samples
// that ran their whole length at a finite cost; summed in sample order.
bool Pbsto::weightedMean(int samples)
{
  const size_t n = mean_.size();
  const auto usable = [&](const Trajectory& t) { return std::isfinite(t.cost) && t.controls.size() == n; };
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (int k = 0; k < samples; ++k)
  {
    if (!usable(samples_[k])) continue;
    low = std::min(low, samples_[k].cost);
    high = std::max(high, samples_[k].cost);
  }
  if (!std::isfinite(low)) return false;
  const double spread = high - low;
  weighted_.controls.assign(n, Control::Zero());
  double total = 0.0;
  for (int k = 0; k < samples; ++k)
  {
    const Trajectory& t = samples_[k];
    if (!usable(t)) continue;
    const double w = spread > 0.0 ? std::exp(-PlannerConstants::kWeightSharpness * (t.cost - low) / spread) : 1.0;
    for (size_t i = 0; i < n; ++i) weighted_.controls[i] += w * t.controls[i];
    total += w;
  }
  for (Control& u : weighted_.controls) u /= total;
  return true;
}

// One batch per iteration, so that a one-iteration re-plan costs one batch,
// not two: at iteration 0, line 1's rollouts go with the samples, which
// perturb `initial` and are used only if line 2's condition holds.
Pbsto::Batch Pbsto::planBatch(int iteration, int max_iterations) const
{
  Batch b;
  b.iteration = iteration;
  b.samples = iteration > 0 || max_iterations > 0 ? noisySamples() : 0;
  b.line1 = iteration == 0 ? 1 + static_cast<int>(alternatives_.size()) : 0;
  b.mean = b.samples > 0 && b.samples < options_.pbsto.samples;
  return b;
}

// Lines 4-7 for sample k: u + noise, rolled out from x_0.
void Pbsto::rollOutSample(int k, const Batch& batch, const Snapshot& start, std::uint64_t seed, int worker)
{
  addNoise(mean_, seed, batch.iteration, k, samples_[k].controls);
  cut_[k] = rollout(*worlds_[worker], start, samples_[k], true);
}

// Ours (pbsto.update: weighted): the samples' cost-weighted mean, rolled out
// by the worker that finished the last sample, so that it never waits and
// is the same whatever order the samples ran in; not when a sample already
// reached the goal (it is returned at once, lines 8-9).
void Pbsto::rollOutWeightedMean(const Batch& batch, const Snapshot& start, int worker)
{
  if (std::find(cut_.begin(), cut_.begin() + batch.samples, 1) != cut_.begin() + batch.samples) return;
  if (!weightedMean(batch.samples)) return;
  weighted_cut_ = rollout(*worlds_[worker], start, weighted_, true);
  weighted_rolled_ = true;
}

void Pbsto::rollOut(const Batch& batch, const Snapshot& start, std::uint64_t seed, PbstoResult& result)
{
  mean_ = result.plan.controls;  // a failed nominal rollout truncates its own controls
  weighted_rolled_ = weighted_cut_ = false;
  std::atomic<int> samples_left(batch.samples);
  const auto task = [&](int index, int worker)
  {
    if (index >= batch.samples)  // line 1: the initial sequence, then the alternatives
    {
      const int a = index - batch.samples;
      rollout(*worlds_[worker], start, a == 0 ? result.plan : alternatives_[a - 1], false);
      return;
    }
    rollOutSample(index, batch, start, seed, worker);
    const bool last_sample = samples_left.fetch_sub(1, std::memory_order_acq_rel) == 1;
    if (last_sample && batch.mean) rollOutWeightedMean(batch, start, worker);
  };
  pool_.parallelFor(batch.samples + batch.line1, task);
}

// The work of the batch, counted the same on any machine (the study's time
// budget charges it: ReplanOptions::charge_per_rollout_action).
void Pbsto::countWork(const Batch& batch, PbstoResult& result) const
{
  for (int k = 0; k < batch.samples; ++k) countRollout(samples_[k], result);
  if (batch.line1 > 0) countRollout(result.plan, result);
  for (int a = 0; a + 1 < batch.line1; ++a) countRollout(alternatives_[a], result);
  if (weighted_rolled_) countRollout(weighted_, result);
}

// Line 1: the initial sequence's rollout; ours, the cheapest of it and the
// alternatives, the first of equals, so that their order alone decides ties.
void Pbsto::keepCheapestOfLine1(const Batch& batch, PbstoResult& result)
{
  if (!result.plan.stable) ++result.unstable_rollouts, result.last_problem = result.plan.problem;
  for (int a = 0; a + 1 < batch.line1; ++a)
    if (alternatives_[a].stable && alternatives_[a].cost < result.plan.cost) std::swap(result.plan, alternatives_[a]);
}

// Lines 8-9: the first sample (in sample order) that reached the goal is the
// plan, returned at once; true then. Otherwise `best` is the cheapest stable
// sample (-1: none), and the weighted mean, if cheaper, takes its place.
bool Pbsto::returnSampleAtGoal(const Batch& batch, PbstoResult& result, int& best)
{
  const auto returnPlan = [&](Trajectory& reached)
  {
    std::swap(result.plan, reached);
    result.cut_short = result.below_threshold = true;
    result.safe = true;
    return true;
  };
  best = -1;
  for (int k = 0; k < batch.samples; ++k)
  {
    if (!samples_[k].stable)
    {
      ++result.unstable_rollouts;
      result.last_problem = samples_[k].problem;
      continue;
    }
    if (cut_[k]) return returnPlan(samples_[k]);
    if (best < 0 || samples_[k].cost < samples_[best].cost) best = k;
  }
  if (!weighted_rolled_ || best < 0) return false;
  if (weighted_cut_) return returnPlan(weighted_);
  if (weighted_.stable && weighted_.cost < samples_[best].cost) std::swap(samples_[best], weighted_);
  return false;
}

// Lines 10-13: the best sample replaces the plan only if it is cheaper.
void Pbsto::keepCheapestSample(int best, PbstoResult& result)
{
  if (best >= 0 && samples_[best].cost < result.plan.cost) std::swap(result.plan, samples_[best]);
}

PbstoResult Pbsto::optimize(const WorldState& x0, const std::vector<Control>& initial, int max_iterations,
                            std::uint64_t seed, const std::vector<std::vector<Control>>& alternatives,
                            const Enough& enough)
{
  PbstoResult result;
  result.iteration_limit = max_iterations;
  cost_.observeClutter(x0);
  World& first = *worlds_.front();
  first.setState(x0);
  if (options_.pbsto.freeze_margin > 0.0) first.freezeOutOfReach();
  const Snapshot start = first.snapshot();  // every rollout starts here, frozen alike
  result.plan.controls = initial;
  alternatives_.resize(alternatives.size());
  for (size_t a = 0; a < alternatives.size(); ++a) alternatives_[a].controls = alternatives[a];

  for (int iteration = 0;; ++iteration)
  {
    const Batch batch = planBatch(iteration, max_iterations);
    rollOut(batch, start, seed, result);  // line 1 at iteration 0; lines 4-7
    countWork(batch, result);
    if (iteration == 0) keepCheapestOfLine1(batch, result);
    if (iteration >= max_iterations || reachesGoal(result.plan)) break;  // line 2
    result.iterations = iteration + 1;
    int best = -1;
    if (returnSampleAtGoal(batch, result, best)) return result;  // lines 8-9
    keepCheapestSample(best, result);                            // lines 10-13
    if (result.iterations >= max_iterations || reachesGoal(result.plan)) break;
    if ((interrupt_ && interrupt_()) || (enough && enough(result)))
    {
      result.interrupted = true;
      break;
    }
  }
  result.below_threshold = reachesGoal(result.plan);
  result.safe = result.plan.stable && result.plan.safe;
  return result;
}

}  // namespace gic

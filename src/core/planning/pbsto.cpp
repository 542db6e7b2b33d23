#include "grasp_in_clutter/core/planning/pbsto.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "grasp_in_clutter/core/common/rng.h"
#include "grasp_in_clutter/core/planning/countdown.h"

namespace gic {

namespace {

// SplitMix64 finaliser: independent seeds for (seed, iteration, sample).
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace

Pbsto::Pbsto(std::shared_ptr<const WorldModel> planning_model, const PlannerOptions& options,
             int target)
    : model_(std::move(planning_model)),
      options_(options),
      cost_(*model_, options.cost, target),
      pool_(options.pbsto.threads),
      samples_(options.pbsto.samples),
      cut_(options.pbsto.samples, 0) {
  for (int w = 0; w < pool_.size(); ++w) worlds_.push_back(std::make_unique<World>(model_));
  // The robot's velocity limits (actuator ctrlrange); the opening rate is
  // split over two fingers.
  const mjtNum* range = model_->model()->actuator_ctrlrange;
  for (int j = 0; j < 3; ++j) control_min_[j] = range[2 * j], control_max_[j] = range[2 * j + 1];
  control_min_[3] = 2.0 * range[6];
  control_max_[3] = 2.0 * range[7];
}

void Pbsto::setGoal(int target, double time_limit) {
  if (target < 0 || target >= model_->objectCount())
    throw std::invalid_argument("no object " + std::to_string(target) + " in the planning world");
  if (!(time_limit > 0.0)) throw std::invalid_argument("the time limit must be positive");
  cost_.setTarget(target);
  options_.replan.time_limit = time_limit;
}

void Pbsto::addNoise(const std::vector<Control>& mean, std::uint64_t seed, int iteration,
                     int sample, std::vector<Control>& out) const {
  Rng rng(mix(seed ^ mix(static_cast<std::uint64_t>(iteration) << 20 ^ sample)));
  const bool fine = sample >= noisySamples() - options_.pbsto.fine_samples;
  const Control stddev = options_.pbsto.sampling_stddev * (fine ? options_.pbsto.fine_scale : 1.0) *
                         options_.pbsto.noise_scale;
  out.resize(mean.size());
  const double max_speed = options_.pbsto.max_speed;
  for (size_t t = 0; t < mean.size(); ++t) {
    for (int j = 0; j < 4; ++j)
      out[t][j] = std::clamp(mean[t][j] + (stddev[j] > 0.0 ? rng.gaussian(0.0, stddev[j]) : 0.0),
                             control_min_[j], control_max_[j]);
    // Ours (pbsto.max_speed): objects pushed faster still move when the next
    // rollout starts them from rest, and squeezed ones are thrown (README).
    const double speed = out[t].head<2>().norm();
    if (max_speed > 0.0 && speed > max_speed) out[t].head<2>() *= max_speed / speed;
  }
}

bool Pbsto::rollout(World& world, const Snapshot& start, Trajectory& trajectory,
                    bool cut_at_threshold) const {
  const int n = static_cast<int>(trajectory.controls.size());
  const double duration = options_.pbsto.control_duration;
  world.restore(start);
  trajectory.states.resize(n + 1);
  world.readState(trajectory.states[0]);
  trajectory.stable = true;
  trajectory.safe = true;
  trajectory.problem.clear();
  double running = 0.0;
  Control previous = Control::Zero();  // u_t = 0 for t < 0
  for (int t = 0; t < n; ++t) {
    const Control& u = trajectory.controls[t];
    const StepResult step = world.step(u, duration);
    if (!step.ok) {
      trajectory.problem = step.problem;
      // Keep only what was predicted before the physics broke; never chosen.
      trajectory.controls.resize(t);
      trajectory.states.resize(t + 1);
      trajectory.stable = false;
      trajectory.cost = std::numeric_limits<double>::infinity();
      return false;
    }
    world.readState(trajectory.states[t + 1]);
    if (options_.feasibility.reject_unsafe && predictsFailure(trajectory.states[t + 1])) {
      trajectory.controls.resize(t + 1);  // kept to be drawn; never chosen
      trajectory.states.resize(t + 2);
      trajectory.safe = false;
      trajectory.cost = std::numeric_limits<double>::infinity();
      return false;
    }
    running += cost_.step(previous, u, trajectory.states[t], trajectory.states[t + 1]);
    if (options_.cost.w_before > 0.0 && !graspReady(trajectory.states[t + 1]))  // off: no extra work per step
      running += cost_.beforeTarget(trajectory.states[t + 1]);
    previous = u;
    const double total = running + cost_.planningTerminal(trajectory.states[0], trajectory.states[t + 1]);
    if (cut_at_threshold && t + 1 >= options_.pbsto.min_steps && t + 1 < n &&
        reachesGoal(trajectory.states[t + 1], total)) {
      trajectory.controls.resize(t + 1);  // lines 8-9
      trajectory.states.resize(t + 2);
      trajectory.cost = total;
      return true;
    }
    if (t == n - 1) trajectory.cost = total;
  }
  if (n == 0) trajectory.cost = cost_.planningTerminal(trajectory.states[0], trajectory.states[0]);
  return false;
}

Snapshot Pbsto::settledStart(World& world, const WorldState& x0, const StartMotion* motion) const {
  world.setState(x0);
  if (motion && motion->window > 0.0) world.setVelocitiesFrom(motion->earlier, x0, motion->window);
  const Snapshot observed = world.snapshot();
  if (!(options_.pbsto.settle_time > 0.0)) return observed;
  // Ours (pbsto.settle_time): the observed poses of objects whose planning
  // shapes are larger than the true ones overlap; MuJoCo pushes them apart
  // in the first steps of every rollout, and an object so moved outside the
  // safe zone costs e^(k * 2 cm) in each, whatever the robot does, so the
  // candidates are ranked by that term's noise (docs/notebook/levers.md, "Settling only where the observed poses overlap"). Let
  // them settle with the robot held still, then plan from there;
  // (settle_overlap_depth) only when such an overlap is there.
  const double depth = options_.pbsto.settle_overlap_depth;
  if (depth > 0.0 && world.deepestOverlap() <= depth) return observed;
  if (!world.stepPhysics(Control::Zero(), world.worldModel().stepsFor(options_.pbsto.settle_time)).ok)
    return observed;
  return world.snapshot();
}

WorldState Pbsto::predict(const WorldState& earlier, const WorldState& x, double window, const Control& u,
                          double rest, std::optional<StartMotion>* end_motion) {
  World& world = *worlds_.front();
  world.setState(x);
  if (window > 0.0) world.setVelocitiesFrom(earlier, x, window);
  // In whole physics steps, the end window too, so that the predicted
  // velocities divide by the time the two predicted states are apart.
  const WorldModel& m = world.worldModel();
  const int steps = m.stepsFor(rest);
  const int end_steps = options_.replan.velocity_window > 0.0 ? m.stepsFor(options_.replan.velocity_window) : 0;
  if (end_motion && end_steps > 0 && end_steps < steps) {
    if (!world.stepPhysics(u, steps - end_steps).ok) return x;
    const WorldState before_end = world.state();
    if (!world.stepPhysics(u, end_steps).ok) return x;
    *end_motion = StartMotion{before_end, end_steps * m.model()->opt.timestep};
    return world.state();
  }
  if (!world.stepPhysics(u, steps).ok) return x;
  return world.state();
}

bool Pbsto::predictClosing(const WorldState& x, const std::vector<Control>& turn, double duration,
                           const Control& closing, double close_duration) {
  World& world = *worlds_.front();
  world.setState(x);
  for (const Control& u : turn)
    if (!world.step(u, duration).ok || predictsFailure(world.state())) return false;
  const bool held = world.closeGripper(cost_.target(), closing, close_duration);
  return held && !predictsFailure(world.state());
}

bool Pbsto::reachesGoal(const WorldState& final_state, double cost) const {
  return cost <= options_.pbsto.cost_threshold && graspReady(final_state);
}

void Pbsto::setRobustModels(std::vector<std::shared_ptr<const WorldModel>> models) {
  if (static_cast<int>(models.size()) > options_.robust.worlds) models.resize(options_.robust.worlds);
  robust_models_ = std::move(models);
  robust_worlds_.clear();
  robust_height_offset_.clear();
  for (const auto& m : robust_models_) {
    if (m->objectCount() != model_->objectCount())
      throw std::invalid_argument("a robust planning world has other objects than the planning world");
    robust_worlds_.emplace_back();
    for (int w = 0; w < pool_.size(); ++w) robust_worlds_.back().push_back(std::make_unique<World>(m));
    std::vector<double> offset;
    for (int i = 0; i < m->objectCount(); ++i)
      offset.push_back(0.5 * (m->scene().objects[i].height - model_->scene().objects[i].height));
    robust_height_offset_.push_back(offset);
  }
  robust_starts_.resize(robust_models_.size());
  // Line 1's two rollouts or the re-scored candidates, in each world; more
  // goal-reaching samples at once grow it in scoreRobustly.
  robust_trials_.resize(robust_models_.size() * std::max(options_.robust.candidates, 2));
}

void Pbsto::scoreRobustly(const WorldState& x0, const std::vector<Trajectory*>& candidates,
                          PbstoResult& result) {
  const int M = robustWorlds(), C = static_cast<int>(candidates.size());
  if (M == 0 || C == 0) return;
  if (static_cast<int>(robust_trials_.size()) < M * C) robust_trials_.resize(M * C);
  // The same observed poses in each drawn world, every upright object
  // standing on the table with its own height.
  for (int m = 0; m < M; ++m) {
    WorldState x = x0;
    for (size_t i = 0; i < x.objects.size(); ++i)
      if (x.objects[i].tilt() < 0.3) x.objects[i].position.z() += robust_height_offset_[m][i];
    robust_starts_[m] = settledStart(*robust_worlds_[m][0], x);
  }
  pool_.parallelFor(M * C, [&](int task, int worker) {
    const int c = task / M, m = task % M;
    Trajectory& trial = robust_trials_[task];
    trial.controls = candidates[c]->controls;
    rollout(*robust_worlds_[m][worker], robust_starts_[m], trial, false);
  });
  for (int c = 0; c < C; ++c) {
    Trajectory& t = *candidates[c];
    double sum = t.cost, worst = t.cost;
    for (int m = 0; m < M; ++m) {
      const Trajectory& trial = robust_trials_[c * M + m];
      ++result.rollouts;
      result.rollout_actions += static_cast<int>(trial.states.size()) - 1;
      const double cost = trial.stable && trial.safe ? trial.cost : std::numeric_limits<double>::infinity();
      sum += cost;
      worst = std::max(worst, cost);
    }
    t.cost = options_.robust.worst_case ? worst : sum / (M + 1);
  }
}

int Pbsto::noisySamples() const {
  const int K = options_.pbsto.samples;
  return options_.pbsto.update == PbstoUpdate::kWeightedMean && K >= 2 ? K - 1 : K;
}

bool Pbsto::weightedMean(int K) {
  const size_t n = mean_.size();
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (int k = 0; k < K; ++k) {
    const Trajectory& t = samples_[k];
    if (!std::isfinite(t.cost) || t.controls.size() != n) continue;
    low = std::min(low, t.cost);
    high = std::max(high, t.cost);
  }
  if (!std::isfinite(low)) return false;
  const double spread = high - low;
  weighted_.controls.assign(n, Control::Zero());
  double total = 0.0;
  for (int k = 0; k < K; ++k) {
    const Trajectory& t = samples_[k];
    if (!std::isfinite(t.cost) || t.controls.size() != n) continue;
    const double w = spread > 0.0 ? std::exp(-options_.pbsto.weight_sharpness * (t.cost - low) / spread) : 1.0;
    for (size_t i = 0; i < n; ++i) weighted_.controls[i] += w * t.controls[i];
    total += w;
  }
  for (Control& u : weighted_.controls) u /= total;
  return true;
}

bool Pbsto::predictsFailure(const WorldState& state) const {
  for (int i = 0; i < model_->objectCount(); ++i)
    if (model_->objectOffTable(state, i)) return true;
  return model_->objectToppled(state, cost_.target());
}

bool Pbsto::graspReady(const WorldState& state) const {
  const int target = cost_.target();
  return model_->inPregrasp(state, target) &&
         (!options_.goal.clear_between_fingers || model_->onlyObjectBetweenFingers(state, target));
}

bool Pbsto::reachesGoal(const Trajectory& trajectory) const {
  return trajectory.stable && !trajectory.states.empty() &&
         reachesGoal(trajectory.states.back(), trajectory.cost);
}

PbstoResult Pbsto::optimize(const WorldState& x0, const std::vector<Control>& initial,
                            int max_iterations, std::uint64_t seed,
                            const std::vector<std::vector<Control>>& alternatives,
                            const StartMotion* motion) {
  PbstoResult result;
  const int K = options_.pbsto.samples;

  const Snapshot start = settledStart(*worlds_[0], x0, motion);
  result.plan.controls = initial;
  const int A = static_cast<int>(alternatives.size());
  if (static_cast<int>(alternatives_.size()) < A) alternatives_.resize(A);
  for (int a = 0; a < A; ++a) alternatives_[a].controls = alternatives[a];

  // Ours (pbsto.update: weighted): of an iteration's K rollouts, K - 1 are
  // noisy samples and the last is their cost-weighted mean.
  const int noisy = noisySamples();
  const bool mean_slot = noisy < K;

  // One parallel batch per iteration, in the order the pool hands out the
  // tasks: the noisy samples; at iteration 0, line 1's rollout and the
  // alternatives, so that a one-iteration re-plan costs one batch, not two
  // (the samples perturb `initial` and are used only if the while condition
  // of line 2 holds); last, the weighted mean, which waits for the samples
  // while line 1 runs. On 2 threads a re-plan's 10 rollouts fill 5 rounds.
  for (int iteration = 0;; ++iteration) {
    const int samples = iteration > 0 || max_iterations > 0 ? noisy : 0;
    const int line1 = iteration == 0 ? 1 + A : 0;
    const bool mean_task = samples > 0 && mean_slot;
    const int batch = samples + line1 + (mean_task ? 1 : 0);
    const bool robust = !robust_models_.empty();
    mean_ = result.plan.controls;  // a failed nominal rollout truncates its own controls
    Countdown sampled(samples);
    bool mean_rolled = false, mean_cut = false;
    pool_.parallelFor(batch, [&](int task, int worker) {
      if (task < samples) {
        addNoise(mean_, seed, iteration, task, samples_[task].controls);
        cut_[task] = rollout(*worlds_[worker], start, samples_[task], true);
        sampled.arrive();
      } else if (task == samples && line1 > 0) {
        rollout(*worlds_[worker], start, result.plan, false);
      } else if (task < samples + line1) {
        rollout(*worlds_[worker], start, alternatives_[task - samples - 1], false);
      } else {
        sampled.wait();
        // A sample that reached the goal is returned at once (lines 8-9);
        // with robust rollouts it may yet be rejected, so the mean is needed.
        if (!robust && std::find(cut_.begin(), cut_.begin() + samples, 1) != cut_.begin() + samples) return;
        if (!weightedMean(samples)) return;
        mean_cut = rollout(*worlds_[worker], start, weighted_, true);
        mean_rolled = true;
      }
    });
    // The work of the batch, counted the same on any machine (the study's
    // time budget charges it; ReplanOptions::charge_per_rollout_action).
    auto count = [&result](const Trajectory& t) {
      ++result.rollouts;
      result.rollout_actions += static_cast<int>(t.states.size()) - 1;
    };
    for (int k = 0; k < samples; ++k) count(samples_[k]);
    if (line1 > 0) count(result.plan);
    for (int a = 0; a < A && line1 > 0; ++a) count(alternatives_[a]);
    if (mean_rolled) count(weighted_);
    if (iteration == 0) {
      if (!result.plan.stable) ++result.unstable_rollouts, result.last_problem = result.plan.problem;
      if (robust) {
        std::vector<Trajectory*> line1{&result.plan};
        for (int a = 0; a < A; ++a) line1.push_back(&alternatives_[a]);
        scoreRobustly(x0, line1, result);
      }
      // The cheapest of line 1's rollouts; the first of equals, so that the
      // order of the alternatives alone decides ties.
      for (int a = 0; a < A; ++a)
        if (alternatives_[a].stable && alternatives_[a].cost < result.plan.cost)
          std::swap(result.plan, alternatives_[a]);
    }
    if (iteration >= max_iterations || reachesGoal(result.plan)) break;  // line 2
    result.iterations = iteration + 1;

    // Lines 8-9: a sample that reached the goal is returned at once; with
    // robust rollouts, only if it stays safe in every drawn world.
    auto returnIfGoal = [&](const std::vector<Trajectory*>& reached) {
      if (robust && !reached.empty()) scoreRobustly(x0, reached, result);
      for (Trajectory* t : reached)
        if (std::isfinite(t->cost)) {
          std::swap(result.plan, *t);
          result.cut_short = result.below_threshold = true;
          result.safe = true;
          return true;
        }
      return false;
    };
    int best = -1;
    std::vector<Trajectory*> reached;
    for (int k = 0; k < samples; ++k) {
      if (!samples_[k].stable) {
        ++result.unstable_rollouts;
        result.last_problem = samples_[k].problem;
        continue;
      }
      if (cut_[k]) {
        reached.push_back(&samples_[k]);
        if (!robust) break;  // the first one, as the paper
        continue;
      }
      if (best < 0 || samples_[k].cost < samples_[best].cost) best = k;
    }
    if (returnIfGoal(reached)) return result;
    // Ours (pbsto.update: weighted): the cost-weighted mean of the samples
    // (STOMP's exp(-h (C - C_min) / (C_max - C_min)) weights), rolled out
    // in the batch, competes with the best one; the noise averages out of it.
    if (mean_rolled && best >= 0) {
      if (mean_cut && returnIfGoal({&weighted_})) return result;
      if (weighted_.stable && !mean_cut && weighted_.cost < samples_[best].cost)
        std::swap(samples_[best], weighted_);
    }
    // Ours (robust rollouts): the cheapest few, re-scored; the best of them.
    if (robust && best >= 0) {
      std::vector<Trajectory*> cheapest;
      for (int k = 0; k < samples; ++k)
        if (samples_[k].stable && !cut_[k] && std::isfinite(samples_[k].cost)) cheapest.push_back(&samples_[k]);
      std::sort(cheapest.begin(), cheapest.end(),
                [](const Trajectory* a, const Trajectory* b) { return a->cost < b->cost; });
      if (static_cast<int>(cheapest.size()) > options_.robust.candidates) cheapest.resize(options_.robust.candidates);
      scoreRobustly(x0, cheapest, result);
      best = -1;
      for (int k = 0; k < samples; ++k)
        if (std::find(cheapest.begin(), cheapest.end(), &samples_[k]) != cheapest.end() &&
            (best < 0 || samples_[k].cost < samples_[best].cost))
          best = k;
    }
    if (best >= 0 && samples_[best].cost < result.plan.cost)  // lines 10-13
      std::swap(result.plan, samples_[best]);
    if (result.iterations >= max_iterations || reachesGoal(result.plan)) break;
    if (interrupt_ && interrupt_()) {
      result.interrupted = true;
      break;
    }
  }
  result.below_threshold = reachesGoal(result.plan);
  result.safe = result.plan.stable && result.plan.safe;
  return result;
}

}  // namespace gic

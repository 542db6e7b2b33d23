// Benchmark of the planner (not a test: run it on a quiet machine and read
// the medians). --objects N: scenes with N other objects (the paper's 15).
// Prints one JSON object:
//   mj_step_us          bare mj_step in the planning world of paper scene 0
//   rollout_ms          one rollout of the six initial actions, one thread
//   iteration_ms        one PBSTO iteration: K rollouts on the thread pool
//   parallel_efficiency K * rollout_ms / (threads * iteration_ms)
//   rollout_overhead    rollout_ms / (steps * mj_step_us / 1000)
//   replan_p50_s, replan_p95_s, initial_plan_p50_s
//                       over OR runs on --runs scenes at high uncertainty
//   rollouts_per_replan median trajectories rolled out by one re-plan
//   line12_replan_p50_s, line12_replan_p95_s
//                       the same over Alg. 2 line 12's re-plans alone
//   fresh_plan_p50_s    over the fresh plans after a back-off (ours,
//                       feasibility.backoff_iterations); replan_* counts both
//   line12_rollouts_p50, fresh_plan_rollouts_p50
//                       trajectories rolled out by one of each: more of
//                       them, or dearer ones, is what moves their time
//   line12_rollout_actions_p50, line12_seconds_per_action_p50
//                       the actions a line-12 re-plan simulates, and its
//                       wall time per action: longer rollouts or dearer steps
//   mean_contacts       contacts per physics step of the planner's rollouts
//                       (fewer with pbsto.freeze_margin), against
//   full_model_mean_contacts  the same steps with every object simulated
//   prediction_gap_p50_m, _p95_m, _max_m
//                       per plan taken in those runs, how far its predicted
//                       end is from a replay of its controls in the full
//                       model (gripper and objects, the largest gap): what
//                       freezing objects out of reach changes
//   chaos_gap_p50_m, _p95_m, _max_m
//                       the same replay with every object's start moved by
//                       1 µm: how far the pushes themselves carry a difference
//   seconds_per_rollout_action
//                       iteration_ms / (K * actions): the wall time one
//                       simulated action costs on the pool; the study charges
//                       planning to its budget at this rate
//                       (replan.charge_per_rollout_action)
//
//   bench_planner [--json] [--runs N] [--threads T] [--repeats R]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "grasp_in_clutter/core/planning/pbsto.h"
#include "grasp_in_clutter/core/planning/straight_line.h"
#include "grasp_in_clutter/core/scene/random_scene.h"
#include "grasp_in_clutter/core/study/experiment.h"

namespace
{

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}

double quantile(std::vector<double> v, double q)
{
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

struct Args
{
  int runs = 5, threads = 0, repeats = 9;
  int objects = 15;  // other objects in the scenes (the paper's 15)
};

bool parseArgs(int argc, char** argv, Args& a)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--json") continue;  // the output is always JSON; the flag is accepted for scripts
    if (arg == "--runs" && i + 1 < argc)
      a.runs = std::max(1, std::atoi(argv[++i]));
    else if (arg == "--threads" && i + 1 < argc)
      a.threads = std::max(0, std::atoi(argv[++i]));
    else if (arg == "--repeats" && i + 1 < argc)
      a.repeats = std::max(1, std::atoi(argv[++i]));
    else if (arg == "--objects" && i + 1 < argc)
      a.objects = std::max(0, std::atoi(argv[++i]));
    else
      return false;
  }
  return true;
}

// The medians of the micro-benchmarks on scene 0.
struct Micro
{
  double step_us = 0, rollout_ms = 0, iteration_ms = 0;
  int steps = 0, actions = 0, threads = 0;
  double full_contacts = 0, rollout_contacts = 0;  // mean contacts per physics step
};

// With a threshold nothing reaches, so that no rollout is cut short.
Micro microBenchmarks(const gic::StudySetup& setup, gic::PlannerOptions options, int repeats)
{
  options.pbsto.cost_threshold = -1.0;
  gic::RandomSceneOptions scene;
  scene.other_objects = setup.other_objects;
  const auto model = gic::WorldModel::build(gic::makeRandomScene(0, scene), setup.planning_world);
  gic::Pbsto planner(model, options, model->targetIndex(), setup.base);
  gic::World scratch(model);
  const gic::WorldState x0 = scratch.state();
  gic::World planning(model);  // a planner worker's world: frozen as the planner freezes
  if (options.pbsto.freeze_margin > 0.0)
  {
    planning.enableFreezing(options.pbsto.freeze_margin);
    planning.freezeOutOfReach();
  }
  if (setup.base) planning.limitCommandsAsTheBase(setup.base->limits, setup.base->mount);
  const gic::Snapshot planning_start = planning.snapshot();
  long long full_steps = 0, full_contacts = 0;
  const auto controls = gic::straightLineControls(*model, x0, model->targetIndex(), options.replan.initial_actions,
                                                  options.replan.initial_speed, 1.0);
  Micro m;
  m.actions = static_cast<int>(controls.size());
  m.steps = m.actions * model->stepsFor(1.0);
  m.threads = planner.threads();
  std::vector<double> step_us, rollout_ms, iteration_ms;
  const gic::Snapshot start = scratch.snapshot();
  for (int r = 0; r < repeats; ++r)
  {
    scratch.restore(start);
    mjData* d = scratch.data();
    auto t = Clock::now();
    for (const gic::Control& u : controls)
    {
      d->ctrl[0] = u[0], d->ctrl[1] = u[1], d->ctrl[2] = u[2];
      for (int s = 0; s < model->stepsFor(1.0); ++s)
      {
        mj_step(model->model(), d);
        ++full_steps;
        full_contacts += d->ncon;
      }
    }
    step_us.push_back(1e6 * seconds(t) / m.steps);

    gic::Trajectory trajectory;
    trajectory.controls = controls;
    t = Clock::now();
    planner.rollout(planning, planning_start, trajectory, false);
    rollout_ms.push_back(1e3 * seconds(t));

    constexpr int kIterations = 5;
    t = Clock::now();
    planner.optimize(x0, controls, 0, r);
    const double nominal_only = seconds(t);
    t = Clock::now();
    planner.optimize(x0, controls, kIterations, r);
    iteration_ms.push_back(1e3 * (seconds(t) - nominal_only) / kIterations);
  }
  m.step_us = quantile(step_us, 0.5);
  m.rollout_ms = quantile(rollout_ms, 0.5);
  m.iteration_ms = quantile(iteration_ms, 0.5);
  m.full_contacts = static_cast<double>(full_contacts) / full_steps;
  m.rollout_contacts = planning.contactCount().mean();  // the nominal rollouts, in a frozen worker's world
  return m;
}

// Planning times over whole OR runs at high uncertainty, as the paper reports them.
struct Runs
{
  std::vector<double> replans, initial, replan_rollouts, line12, fresh, line12_rollouts, fresh_rollouts, line12_actions,
      line12_per_action;
  // Per plan taken: how far its predicted end is from the full model's
  // replay of its controls (the largest of the gripper's and every object's
  // position gap) [m]: what pbsto.freeze_margin changes in a prediction.
  std::vector<double> prediction_gap;
  // The same replay with every object's start moved by 1 µm: how much the
  // pushes themselves amplify a difference.
  std::vector<double> chaos_gap;
};

// nudge [m]: every object's start moved by this along x first, for the
// chaos of the pushes themselves: how far a micrometre grows by a plan's end.
double predictionGap(const std::shared_ptr<const gic::WorldModel>& model, const std::optional<gic::BaseConfig>& base,
                     const gic::Trajectory& plan, double nudge = 0.0)
{
  gic::World full(model);
  if (base) full.limitCommandsAsTheBase(base->limits, base->mount);  // as the rollouts did
  gic::WorldState start = plan.states.front();
  for (gic::ObjectPose& o : start.objects) o.position.x() += nudge;
  full.setState(start);
  for (const gic::Control& u : plan.controls)
    if (!full.step(u, 1.0).ok) return -1.0;
  const gic::WorldState replay = full.state(), &predicted = plan.states.back();
  double gap = (replay.robot.head<2>() - predicted.robot.head<2>()).norm();
  for (size_t i = 0; i < replay.objects.size(); ++i)
    gap = std::max(gap, (replay.objects[i].position - predicted.objects[i].position).norm());
  return gap;
}

Runs orRuns(const gic::StudySetup& setup, const gic::PlannerOptions& options, int runs)
{
  Runs out;
  for (int s = 0; s < runs; ++s)
  {
    const gic::RunSpec spec{static_cast<std::uint64_t>(s), gic::Uncertainty::high(),
                            gic::Strategy::kOnlineReplanning};
    std::vector<gic::Trajectory> plans;
    gic::RunHooks hooks;
    hooks.on_plan = [&](const gic::Trajectory& t)
    {
      if (t.stable && !t.controls.empty()) plans.push_back(t);
    };
    const gic::RunRecord record = gic::runExperiment(spec, setup, options, hooks);
    const gic::RunResult& r = record.result;
    const auto planning_model = gic::buildStudyWorlds(spec, setup).planning_model;
    for (const gic::Trajectory& t : plans)
    {
      const double gap = predictionGap(planning_model, setup.base, t),
                   chaos = predictionGap(planning_model, setup.base, t, 1e-6);
      if (gap >= 0.0 && chaos >= 0.0)
      {
        out.prediction_gap.push_back(gap);
        out.chaos_gap.push_back(chaos);
      }
    }
    out.initial.push_back(r.initial_plan_s);
    out.replans.insert(out.replans.end(), r.replan_s.begin(), r.replan_s.end());
    out.replan_rollouts.insert(out.replan_rollouts.end(), r.replan_rollouts.begin(), r.replan_rollouts.end());
    for (size_t i = 0; i < r.replan_s.size(); ++i)
    {
      (r.replan_fresh[i] ? out.fresh : out.line12).push_back(r.replan_s[i]);
      (r.replan_fresh[i] ? out.fresh_rollouts : out.line12_rollouts).push_back(r.replan_rollouts[i]);
      if (r.replan_fresh[i] || r.replan_rollout_actions[i] == 0) continue;
      out.line12_actions.push_back(r.replan_rollout_actions[i]);
      out.line12_per_action.push_back(r.replan_s[i] / r.replan_rollout_actions[i]);
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv)
{
  Args args;
  if (!parseArgs(argc, argv, args))
  {
    std::fprintf(stderr, "usage: bench_planner [--json] [--runs N] [--threads T] [--repeats R] [--objects N]\n");
    return 2;
  }
  gic::StudySetup setup(gic::loadWorldOptions(gic::defaultConfigDir() + "/world.yaml"));
  setup.other_objects = args.objects;
  gic::PlannerOptions options = gic::loadPlannerOptions(gic::defaultConfigDir() + "/planner.yaml");
  options.pbsto.threads = args.threads;
  const Micro m = microBenchmarks(setup, options, args.repeats);
  const Runs r = orRuns(setup, options, args.runs);
  const int K = options.pbsto.samples;
  std::printf(
      "{\"threads\": %d, \"K\": %d, \"steps_per_rollout\": %d, \"mj_step_us\": %.1f, "
      "\"rollout_ms\": %.2f, \"iteration_ms\": %.2f, \"parallel_efficiency\": %.3f, "
      "\"rollout_overhead\": %.3f, \"replans_measured\": %zu, \"replan_p50_s\": %.4f, "
      "\"replan_p95_s\": %.4f, \"initial_plan_p50_s\": %.3f, \"or_runs\": %d, "
      "\"rollouts_per_replan\": %.0f, \"seconds_per_rollout_action\": %.6f, "
      "\"line12_replans\": %zu, \"line12_replan_p50_s\": %.4f, \"line12_replan_p95_s\": %.4f, "
      "\"fresh_plans\": %zu, \"fresh_plan_p50_s\": %.4f, \"line12_rollouts_p50\": %.0f, "
      "\"fresh_plan_rollouts_p50\": %.0f, \"line12_rollout_actions_p50\": %.0f, "
      "\"line12_seconds_per_action_p50\": %.6f, \"mean_contacts\": %.1f, "
      "\"full_model_mean_contacts\": %.1f, \"plans_replayed\": %zu, \"prediction_gap_p50_m\": %.2e, "
      "\"prediction_gap_p95_m\": %.2e, \"prediction_gap_max_m\": %.2e, \"chaos_gap_p50_m\": %.2e, "
      "\"chaos_gap_p95_m\": %.2e, \"chaos_gap_max_m\": %.2e}\n",
      m.threads, K, m.steps, m.step_us, m.rollout_ms, m.iteration_ms, K * m.rollout_ms / (m.threads * m.iteration_ms),
      m.rollout_ms / (m.steps * m.step_us / 1000.0), r.replans.size(), quantile(r.replans, 0.5),
      quantile(r.replans, 0.95), quantile(r.initial, 0.5), args.runs, quantile(r.replan_rollouts, 0.5),
      m.iteration_ms / 1000.0 / (K * static_cast<double>(m.actions)), r.line12.size(), quantile(r.line12, 0.5),
      quantile(r.line12, 0.95), r.fresh.size(), quantile(r.fresh, 0.5), quantile(r.line12_rollouts, 0.5),
      quantile(r.fresh_rollouts, 0.5), quantile(r.line12_actions, 0.5), quantile(r.line12_per_action, 0.5),
      m.rollout_contacts, m.full_contacts,
      r.prediction_gap.size(), quantile(r.prediction_gap, 0.5), quantile(r.prediction_gap, 0.95),
      quantile(r.prediction_gap, 1.0), quantile(r.chaos_gap, 0.5), quantile(r.chaos_gap, 0.95),
      quantile(r.chaos_gap, 1.0));
  return 0;
}

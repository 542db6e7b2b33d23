// Benchmark of the planner (not a test: run it on a quiet machine and read
// the medians). Prints one JSON object:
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
#include <string>
#include <vector>

#include "grasp_in_clutter/core/study/experiment.h"
#include "grasp_in_clutter/core/planning/pbsto.h"
#include "grasp_in_clutter/core/scene/random_scene.h"
#include "grasp_in_clutter/core/planning/straight_line.h"

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 5, threads = 0, repeats = 9;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json") json = true;
    else if (a == "--runs" && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--threads" && i + 1 < argc) threads = std::max(0, std::atoi(argv[++i]));
    else if (a == "--repeats" && i + 1 < argc) repeats = std::max(1, std::atoi(argv[++i]));
    else {
      std::fprintf(stderr, "usage: bench_planner [--json] [--runs N] [--threads T] [--repeats R]\n");
      return 2;
    }
  }
  const gic::WorldOptions world = gic::loadWorldOptions(gic::defaultConfigDir() + "/world.yaml");
  gic::PlannerOptions options = gic::loadPlannerOptions(gic::defaultConfigDir() + "/planner.yaml");
  options.pbsto.threads = threads;

  // Micro-benchmarks on scene 0, with a threshold nothing reaches so that no
  // rollout is cut short.
  gic::PlannerOptions micro = options;
  micro.pbsto.cost_threshold = -1.0;
  const auto model = gic::WorldModel::build(gic::makeRandomScene(0), world);
  gic::Pbsto planner(model, micro, model->targetIndex());
  gic::World scratch(model);
  const gic::WorldState x0 = scratch.state();
  const auto controls = gic::straightLineControls(*model, x0, model->targetIndex(),
                                                  options.replan.initial_actions,
                                                  options.replan.initial_speed, 1.0);
  const int steps = static_cast<int>(controls.size()) * model->stepsFor(1.0);

  std::vector<double> step_us, rollout_ms, iteration_ms;
  const gic::Snapshot start = scratch.snapshot();
  for (int r = 0; r < repeats; ++r) {
    scratch.restore(start);
    mjData* d = scratch.data();
    auto t = Clock::now();
    for (const gic::Control& u : controls) {
      d->ctrl[0] = u[0], d->ctrl[1] = u[1], d->ctrl[2] = u[2];
      for (int s = 0; s < model->stepsFor(1.0); ++s) mj_step(model->model(), d);
    }
    step_us.push_back(1e6 * seconds(t) / steps);

    gic::Trajectory trajectory;
    trajectory.controls = controls;
    t = Clock::now();
    planner.rollout(scratch, start, trajectory, false);
    rollout_ms.push_back(1e3 * seconds(t));

    constexpr int kIterations = 5;
    t = Clock::now();
    planner.optimize(x0, controls, 0, r);
    const double nominal_only = seconds(t);
    t = Clock::now();
    planner.optimize(x0, controls, kIterations, r);
    iteration_ms.push_back(1e3 * (seconds(t) - nominal_only) / kIterations);
  }

  // Whole OR runs for the planning times the paper reports.
  std::vector<double> replans, initial, replan_rollouts, line12, fresh;
  for (int s = 0; s < runs; ++s) {
    const gic::RunRecord record = gic::runExperiment(
        {static_cast<std::uint64_t>(s), gic::UncertaintyLevel::kHigh, gic::Strategy::kOnlineReplanning},
        world, options);
    initial.push_back(record.result.initial_plan_s);
    replans.insert(replans.end(), record.result.replan_s.begin(), record.result.replan_s.end());
    replan_rollouts.insert(replan_rollouts.end(), record.result.replan_rollouts.begin(),
                           record.result.replan_rollouts.end());
    for (size_t i = 0; i < record.result.replan_s.size(); ++i)
      (record.result.replan_fresh[i] ? fresh : line12).push_back(record.result.replan_s[i]);
  }

  const double mj = quantile(step_us, 0.5), roll = quantile(rollout_ms, 0.5),
               iter = quantile(iteration_ms, 0.5);
  const int K = options.pbsto.samples;
  std::printf(
      "{\"threads\": %d, \"K\": %d, \"steps_per_rollout\": %d, \"mj_step_us\": %.1f, "
      "\"rollout_ms\": %.2f, \"iteration_ms\": %.2f, \"parallel_efficiency\": %.3f, "
      "\"rollout_overhead\": %.3f, \"replans_measured\": %zu, \"replan_p50_s\": %.4f, "
      "\"replan_p95_s\": %.4f, \"initial_plan_p50_s\": %.3f, \"or_runs\": %d, "
      "\"rollouts_per_replan\": %.0f, \"seconds_per_rollout_action\": %.6f, "
      "\"line12_replans\": %zu, \"line12_replan_p50_s\": %.4f, \"line12_replan_p95_s\": %.4f, "
      "\"fresh_plans\": %zu, \"fresh_plan_p50_s\": %.4f}\n",
      planner.threads(), K, steps, mj, roll, iter, K * roll / (planner.threads() * iter),
      roll / (steps * mj / 1000.0), replans.size(), quantile(replans, 0.5), quantile(replans, 0.95),
      quantile(initial, 0.5), runs, quantile(replan_rollouts, 0.5),
      iter / 1000.0 / (K * static_cast<double>(controls.size())), line12.size(), quantile(line12, 0.5),
      quantile(line12, 0.95), fresh.size(), quantile(fresh, 0.5));
  (void)json;  // the output is always JSON; the flag is accepted for scripts
  return 0;
}

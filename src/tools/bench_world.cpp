// Benchmark of the MuJoCo world on the fixed paper scene of seed 0:
//   mj_step_us      bare mj_step, robot pushing into the clutter
//   sim_rate        simulated seconds per wall-clock second of World::step
//                   with high-uncertainty execution noise
// Prints one JSON object. Medians over repeats, one thread.
//
//   bench_world [--repeats R]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "grasp_in_clutter/core/scene/random_scene.h"
#include "grasp_in_clutter/core/planning/straight_line.h"
#include "grasp_in_clutter/core/scene/uncertainty.h"
#include "grasp_in_clutter/core/physics/world.h"

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 9;
  for (int i = 1; i + 1 < argc; i += 2)
    if (std::string(argv[i]) == "--repeats") repeats = std::max(1, std::atoi(argv[i + 1]));
  const gic::Scene scene = gic::makeRandomScene(0);
  const auto model = gic::WorldModel::build(
      scene, gic::loadWorldOptions(gic::defaultConfigDir() + "/world.yaml"));
  gic::World world(model);
  const int target = model->targetIndex();
  const auto controls = gic::straightLineControls(*model, world.state(), target, 8, 0.04, 1.0);
  const int steps_per_action = model->stepsFor(1.0);

  std::vector<double> step_us, sim_rate;
  double contacts = 0;
  for (int r = 0; r < repeats; ++r) {
    world.reset();
    mjData* d = world.data();
    long steps = 0;
    const auto t0 = Clock::now();
    for (const gic::Control& u : controls) {
      d->ctrl[0] = u[0], d->ctrl[1] = u[1], d->ctrl[2] = u[2], d->ctrl[3] = d->ctrl[4] = 0;
      for (int s = 0; s < steps_per_action; ++s, ++steps) {
        mj_step(model->model(), d);
        contacts += d->ncon;
      }
    }
    step_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / steps);

    world.reset();
    world.setVelocityNoise(gic::executionVelocityNoise(gic::UncertaintyLevel::kHigh), r);
    const auto t1 = Clock::now();
    for (const gic::Control& u : controls) world.step(u, 1.0);
    const double wall = std::chrono::duration<double>(Clock::now() - t1).count();
    sim_rate.push_back(world.time() / wall);
    world.setVelocityNoise(0.0, 0);
  }
  std::printf(
      "{\"scene_seed\": 0, \"objects\": %d, \"timestep\": %g, \"repeats\": %d, "
      "\"mean_contacts\": %.1f, \"mj_step_us\": %.2f, \"sim_rate\": %.1f}\n",
      model->objectCount(), model->model()->opt.timestep, repeats,
      contacts / (repeats * controls.size() * steps_per_action), median(step_us),
      median(sim_rate));
  return 0;
}

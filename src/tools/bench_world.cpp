// Benchmark of the MuJoCo world on the fixed paper scene of seed 0:
//   mj_step_us      bare mj_step, robot pushing into the clutter
//   sim_rate        simulated seconds per wall-clock second of World::step
//                   with high-uncertainty execution noise
//   solver_iterations  the constraint solver's mean iterations per step
//   stage_share     with --stages: the share of mj_step's time in each of
//                   MuJoCo's stages (its own timers, in a separate pass, since
//                   timing each stage slows the step)
// Prints one JSON object. Medians over repeats, one thread.
//
//   frozen              with --freeze M: World::step of the same push in the
//                       full model and in one that freezes the objects out
//                       of reach (pbsto.freeze_margin M): each one's step time,
//                       mean contacts and stage times in microseconds
//
//   bench_world [--repeats R] [--stages] [--objects N] [--freeze M]   (N other objects, the paper's 15)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "grasp_in_clutter/core/physics/world.h"
#include "grasp_in_clutter/core/planning/straight_line.h"
#include "grasp_in_clutter/core/scene/random_scene.h"
#include "grasp_in_clutter/core/scene/uncertainty.h"

namespace
{

using Clock = std::chrono::steady_clock;

mjtNum microseconds()
{
  return std::chrono::duration<double, std::micro>(Clock::now().time_since_epoch()).count();
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// mj_step = forward (position: collision, constraint making and the rest;
// velocity; the constraint solver) + integration; MuJoCo times each stage.
void printStageShares(const gic::WorldModel& model, gic::World& world, const std::vector<gic::Control>& controls)
{
  const int steps_per_action = model.stepsFor(1.0);
  mjcb_time = microseconds;
  world.reset();
  mjData* d = world.data();
  for (int t = 0; t < mjNTIMER; ++t) d->timer[t].duration = 0;
  for (const gic::Control& u : controls)
  {
    d->ctrl[0] = u[0], d->ctrl[1] = u[1], d->ctrl[2] = u[2], d->ctrl[3] = d->ctrl[4] = 0;
    for (int s = 0; s < steps_per_action; ++s) mj_step(model.model(), d);
  }
  mjcb_time = nullptr;
  const mjTimerStat* timer = d->timer;
  const double total = timer[mjTIMER_STEP].duration;
  const double collision = timer[mjTIMER_POS_COLLISION].duration, make = timer[mjTIMER_POS_MAKE].duration;
  const double position = timer[mjTIMER_POSITION].duration, velocity = timer[mjTIMER_VELOCITY].duration;
  const double solver = timer[mjTIMER_CONSTRAINT].duration;
  std::printf(
      ", \"stage_share\": {\"collision\": %.3f, \"make_constraints\": %.3f, \"other_position\": %.3f, "
      "\"velocity\": %.3f, \"solver\": %.3f, \"rest\": %.3f}",
      collision / total, make / total, (position - collision - make) / total, velocity / total, solver / total,
      1.0 - (position + velocity + solver) / total);
}

// The push by World::step, full or frozen: the median step time, the mean
// contacts, and a separate pass with MuJoCo's stage timers.
void printWorldStep(const std::shared_ptr<const gic::WorldModel>& model, const std::vector<gic::Control>& controls,
                    double freeze_margin, int repeats)
{
  gic::World world(model);
  if (freeze_margin > 0.0)
  {
    world.enableFreezing(freeze_margin);
    world.freezeOutOfReach();
  }
  const gic::Snapshot start = world.snapshot();
  std::vector<double> step_us;
  const long long steps_before = world.contactCount().steps, contacts_before = world.contactCount().contacts;
  for (int r = 0; r < repeats; ++r)
  {
    world.restore(start);
    const long long steps = world.contactCount().steps;
    const auto t0 = Clock::now();
    for (const gic::Control& u : controls) world.step(u, 1.0);
    step_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count() /
                      (world.contactCount().steps - steps));
  }
  const double contacts = static_cast<double>(world.contactCount().contacts - contacts_before) /
                          (world.contactCount().steps - steps_before);
  const int frozen_at_end = world.frozenCount();
  world.restore(start);
  mjcb_time = microseconds;
  mjData* d = world.data();
  for (int t = 0; t < mjNTIMER; ++t) d->timer[t].duration = 0, d->timer[t].number = 0;
  for (const gic::Control& u : controls) world.step(u, 1.0);
  mjcb_time = nullptr;
  const mjTimerStat* timer = d->timer;
  const double n = timer[mjTIMER_STEP].number;
  const double collision = timer[mjTIMER_POS_COLLISION].duration, make = timer[mjTIMER_POS_MAKE].duration;
  const double position = timer[mjTIMER_POSITION].duration, velocity = timer[mjTIMER_VELOCITY].duration;
  const double solver = timer[mjTIMER_CONSTRAINT].duration, total = timer[mjTIMER_STEP].duration;
  std::printf(
      "{\"world_step_us\": %.2f, \"mean_contacts\": %.1f, \"frozen_at_end\": %d, \"stage_us\": {\"collision\": %.1f, "
      "\"make_constraints\": %.1f, \"other_position\": %.1f, \"velocity\": %.1f, \"solver\": %.1f, \"rest\": %.1f}}",
      median(step_us), contacts, frozen_at_end, collision / n, make / n, (position - collision - make) / n,
      velocity / n, solver / n, (total - position - velocity - solver) / n);
}

}  // namespace

int main(int argc, char** argv)
{
  int repeats = 9;
  bool stages = false;
  double freeze_margin = 0.0;  // --freeze: also the push in a world that freezes
  gic::RandomSceneOptions scene_options;  // --objects: other objects besides the target
  for (int i = 1; i < argc; ++i)
  {
    const std::string flag = argv[i];
    if (flag == "--repeats" && i + 1 < argc)
      repeats = std::max(1, std::atoi(argv[++i]));
    else if (flag == "--stages")
      stages = true;
    else if (flag == "--objects" && i + 1 < argc)
      scene_options.other_objects = std::max(0, std::atoi(argv[++i]));
    else if (flag == "--freeze" && i + 1 < argc)
      freeze_margin = std::atof(argv[++i]);
  }
  const gic::Scene scene = gic::makeRandomScene(0, scene_options);
  const auto model = gic::WorldModel::build(scene, gic::loadWorldOptions(gic::defaultConfigDir() + "/world.yaml"));
  gic::World world(model);
  const int target = model->targetIndex();
  const auto controls = gic::straightLineControls(*model, world.state(), target, 8, 0.04, 1.0);
  const int steps_per_action = model->stepsFor(1.0);

  std::vector<double> step_us, sim_rate;
  double contacts = 0, iterations = 0;
  for (int r = 0; r < repeats; ++r)
  {
    world.reset();
    mjData* d = world.data();
    long steps = 0;
    const auto t0 = Clock::now();
    for (const gic::Control& u : controls)
    {
      d->ctrl[0] = u[0], d->ctrl[1] = u[1], d->ctrl[2] = u[2], d->ctrl[3] = d->ctrl[4] = 0;
      for (int s = 0; s < steps_per_action; ++s, ++steps)
      {
        mj_step(model->model(), d);
        contacts += d->ncon;
        iterations += d->solver_iter;
      }
    }
    step_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / steps);

    world.reset();
    world.setVelocityNoise(gic::Uncertainty::high().executionVelocityNoise(), r);
    const auto t1 = Clock::now();
    for (const gic::Control& u : controls) world.step(u, 1.0);
    const double wall = std::chrono::duration<double>(Clock::now() - t1).count();
    sim_rate.push_back(world.time() / wall);
    world.setVelocityNoise(0.0, 0);
  }
  const double steps = static_cast<double>(repeats * controls.size() * steps_per_action);
  std::printf(
      "{\"scene_seed\": 0, \"objects\": %d, \"timestep\": %g, \"repeats\": %d, "
      "\"mean_contacts\": %.1f, \"solver_iterations\": %.2f, \"mj_step_us\": %.2f, \"sim_rate\": %.1f",
      model->objectCount(), model->model()->opt.timestep, repeats, contacts / steps, iterations / steps,
      median(step_us), median(sim_rate));
  if (stages) printStageShares(*model, world, controls);
  if (freeze_margin > 0.0)
  {
    std::printf(", \"full\": ");
    printWorldStep(model, controls, 0.0, repeats);
    std::printf(", \"frozen\": ");
    printWorldStep(model, controls, freeze_margin, repeats);
  }
  std::printf("}\n");
  return 0;
}

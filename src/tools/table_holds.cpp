// What a table holds under Eq. (3)'s noise alone: each random paper scene is
// left standing, the robot still, with velocity noise beta at every physics
// step; prints per beta the objects off the table and their mean drift. The
// measurement behind kMaxExecutionVelocityNoise (uncertainty.h;
// docs/notebook/where_or_matters.md). Prints one JSON line per beta.
//
//   table_holds [--scenes N] [--seed S] [--seconds T] BETA [BETA ...]   (m/s per physics step)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "grasp_in_clutter/core/physics/world.h"
#include "grasp_in_clutter/core/physics/world_options.h"
#include "grasp_in_clutter/core/scene/random_scene.h"

int main(int argc, char** argv)
try
{
  int scenes = 10, seconds = 30;
  std::uint64_t first_seed = 70000;
  std::vector<double> betas;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if ((arg == "--scenes" || arg == "--seed" || arg == "--seconds") && i + 1 < argc)
    {
      const long value = std::atol(argv[++i]);
      if (arg == "--scenes") scenes = static_cast<int>(value);
      if (arg == "--seed") first_seed = static_cast<std::uint64_t>(value);
      if (arg == "--seconds") seconds = static_cast<int>(value);
      continue;
    }
    char* end = nullptr;
    const double beta = std::strtod(argv[i], &end);
    if (end == argv[i] || *end || !(beta >= 0.0))
    {
      std::fprintf(stderr, "usage: table_holds [--scenes N] [--seed S] [--seconds T] BETA [BETA ...]\n");
      return 2;
    }
    betas.push_back(beta);
  }
  if (betas.empty() || scenes < 1 || seconds < 1)
  {
    std::fprintf(stderr, "usage: table_holds [--scenes N] [--seed S] [--seconds T] BETA [BETA ...]\n");
    return 2;
  }
  const gic::WorldOptions physics = gic::loadWorldOptions(gic::defaultConfigDir() + "/world.yaml");
  for (double beta : betas)
  {
    int off = 0, objects = 0;
    double drift = 0.0;
    for (int k = 0; k < scenes; ++k)
    {
      const auto model = gic::WorldModel::build(gic::makeRandomScene(first_seed + k), physics);
      gic::World world(model);
      const gic::WorldState start = world.state();
      world.setVelocityNoise(beta, first_seed + k);
      for (int t = 0; t < seconds; ++t) world.step(gic::Control::Zero(), 1.0);
      const gic::WorldState end = world.state();
      off += static_cast<int>(model->objectsOffTable(end).size());
      for (size_t i = 0; i < end.objects.size(); ++i, ++objects)
        drift += (end.objects[i].position - start.objects[i].position).head<2>().norm();
    }
    std::printf("{\"beta\": %g, \"scenes\": %d, \"seconds\": %d, \"objects_off_table\": %d, \"mean_drift_m\": %.4f}\n",
                beta, scenes, seconds, off, drift / objects);
  }
  return 0;
}
catch (const std::exception& e)
{
  std::fprintf(stderr, "table_holds: %s\n", e.what());
  return 1;
}

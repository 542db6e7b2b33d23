// How often the contacts throw an object (physics.max_object_speed) under the
// random drive of the physics test (random_drive.h: 60 s of random commands
// per random paper scene). After a problem the velocities are dropped (the
// poses kept) and the drive goes on.
// For trying robot models: GIC_MODELS_DIR points at another models/ folder.
// Prints one JSON object.
//
//   count_throws [--scenes N] [--objects N]   (N other objects; 15, the paper's, unless given)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "grasp_in_clutter/core/physics/random_drive.h"
#include "grasp_in_clutter/core/scene/random_scene.h"

int main(int argc, char** argv)
try
{
  int scenes = 40;
  gic::RandomSceneOptions scene_options;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    if (std::string(argv[i]) == "--scenes") scenes = std::max(1, std::atoi(argv[i + 1]));
    if (std::string(argv[i]) == "--objects") scene_options.other_objects = std::max(0, std::atoi(argv[i + 1]));
  }
  const gic::WorldOptions options = gic::loadWorldOptions(gic::defaultConfigDir() + "/world.yaml");
  int problems = 0;
  std::string seeds_with;  // the scenes with a problem, as a JSON list
  for (int seed = 0; seed < scenes; ++seed)
  {
    gic::World world(gic::WorldModel::build(gic::makeRandomScene(seed, scene_options), options));
    int here = 0;
    gic::randomDrive(world, seed,
                     [&](int, const gic::StepResult& r)
                     {
                       if (r.ok) return;
                       ++here;
                       world.setState(world.state());
                     });
    problems += here;
    if (here > 0) seeds_with += (seeds_with.empty() ? "" : ", ") + std::to_string(seed);
  }
  std::printf("{\"scenes\": %d, \"other_objects\": %d, \"seconds_per_scene\": 60, \"problems\": %d, "
              "\"scenes_with_problems\": [%s]}\n",
              scenes, scene_options.other_objects, problems, seeds_with.c_str());
  return 0;
}
catch (const std::exception& e)
{
  std::fprintf(stderr, "count_throws: %s\n", e.what());
  return 1;
}

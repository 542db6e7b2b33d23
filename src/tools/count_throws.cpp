// How often the contacts throw an object (physics.max_object_speed), under the
// random velocity commands of test_physics (new every 0.5 s, up to 0.1 m/s and
// 0.5 rad/s, the fingers opening and closing at random), for 60 simulated
// seconds per random paper scene, the fingers starting in the clutter. After a
// problem the velocities are dropped (the poses kept) and the run goes on.
// For trying robot models: GIC_MODELS_DIR points at another models/ folder.
// Prints one JSON object.
//
//   count_throws [--scenes N]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "grasp_in_clutter/core/common/rng.h"
#include "grasp_in_clutter/core/physics/world.h"
#include "grasp_in_clutter/core/scene/random_scene.h"

int main(int argc, char** argv) {
  int scenes = 40;
  for (int i = 1; i + 1 < argc; i += 2)
    if (std::string(argv[i]) == "--scenes") scenes = std::max(1, std::atoi(argv[i + 1]));
  const gic::WorldOptions options = gic::loadWorldOptions(gic::defaultConfigDir() + "/world.yaml");
  int problems = 0, scenes_with = 0;
  for (int seed = 0; seed < scenes; ++seed) {
    gic::World world(gic::WorldModel::build(gic::makeRandomScene(seed), options));
    gic::Rng rng(seed + 100);
    gic::WorldState start = world.state();
    start.robot[gic::kRobotY] = -0.25;
    world.setState(start);
    int here = 0;
    for (int i = 0; i < 120; ++i) {
      const gic::Control u(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.5, 0.5),
                           rng.uniform(-0.05, 0.05));
      if (!world.step(u, 0.5).ok) {
        ++here;
        world.setState(world.state());
      }
    }
    problems += here;
    scenes_with += here > 0;
  }
  std::printf("{\"scenes\": %d, \"seconds_per_scene\": 60, \"problems\": %d, \"scenes_with_problems\": %d}\n",
              scenes, problems, scenes_with);
  return 0;
}

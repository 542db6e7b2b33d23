// The foundation demo: a random paper scene, the gripper driven open-loop in a
// straight line at 0.04 m/s toward the target in the MuJoCo execution world,
// and a report of what happened. No planner and no ROS: this shows the world.
//
//   demo_straight_line [--seed N] [--level none|low|medium|high] [--config world.yaml]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "grasp_in_clutter/core/errors.h"
#include "grasp_in_clutter/core/random_scene.h"
#include "grasp_in_clutter/core/straight_line.h"
#include "grasp_in_clutter/core/uncertainty.h"
#include "grasp_in_clutter/core/world.h"

namespace {

int usage(const char* why) {
  std::fprintf(stderr,
               "demo_straight_line: %s\n"
               "usage: demo_straight_line [--seed N] [--level none|low|medium|high] "
               "[--config world.yaml]\n",
               why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t seed = static_cast<std::uint64_t>(std::time(nullptr)) % 100000;
  std::string level_name = "none";
  std::string config = gic::defaultConfigDir() + "/world.yaml";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) return usage(("missing value after " + arg).c_str());
    if (arg == "--seed") {
      char* end = nullptr;
      seed = std::strtoull(argv[++i], &end, 10);
      if (*end) return usage("--seed takes a whole number");
    } else if (arg == "--level") {
      level_name = argv[++i];
    } else if (arg == "--config") {
      config = argv[++i];
    } else {
      return usage(("unknown argument " + arg).c_str());
    }
  }
  try {
    const gic::UncertaintyLevel level = gic::parseUncertaintyLevel(level_name);
    const gic::Scene scene = gic::makeRandomScene(seed);
    const auto model = gic::WorldModel::build(scene, gic::loadWorldOptions(config));
    gic::World world(model);
    world.setVelocityNoise(gic::executionVelocityNoise(level), seed);
    const int target = model->targetIndex();
    const gic::WorldState start = world.state();
    std::printf("scene seed %llu, uncertainty %s: %zu objects, target at (%.3f, %.3f)\n",
                static_cast<unsigned long long>(seed), level_name.c_str(), scene.objects.size(),
                start.objects[target].position.x(), start.objects[target].position.y());

    constexpr double kSpeed = 0.04, kDuration = 1.0;  // the paper's speed and action length
    constexpr int kMaxActions = 20;
    const auto wall_start = std::chrono::steady_clock::now();
    bool reached = false;
    int actions = 0;
    std::string problem;
    for (; actions < kMaxActions && !reached; ++actions) {
      const gic::Control u =
          gic::straightStepToward(*model, world.state(), target, kSpeed, kDuration);
      const gic::StepResult r = world.step(u, kDuration);
      if (!r.ok) {
        problem = r.problem;
        break;
      }
      if (!model->objectsOffTable(world.state()).empty()) break;  // a failure: stop
      reached = model->inPregrasp(world.state(), target);
      std::printf("  action %2d: gripper at (%.3f, %.3f), target %.3f m from the grasp point\n",
                  actions + 1, world.state().robot[0], world.state().robot[1],
                  (world.state().objects[target].position.head<2>() -
                   world.state().robot.head<2>())
                          .norm() -
                      model->gripper().grasp_point);
    }
    bool grasped = false;
    if (reached) {  // close the gripper for 1 s and see whether both fingers hold it
      world.step(gic::Control(0, 0, 0, -0.1), 1.0);
      grasped = world.fingersTouch(target);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

    const gic::WorldState end = world.state();
    int moved = 0;
    for (int i = 0; i < model->objectCount(); ++i)
      if (i != target && (end.objects[i].position - start.objects[i].position).norm() > 0.005) ++moved;
    const auto dropped = model->objectsOffTable(end);
    const char* outcome = !problem.empty()  ? "physics problem"
                          : !dropped.empty() ? "object dropped"
                          : reached          ? "target reached"
                                             : "target not reached";
    std::printf("outcome: %s after %d actions (%.1f s simulated, %.2f s wall)\n", outcome,
                actions, world.time(), wall);
    if (!problem.empty()) std::printf("  problem: %s\n", problem.c_str());
    std::printf("  grasped: %s\n  objects moved more than 5 mm: %d\n  objects dropped: %zu",
                grasped ? "yes" : "no", moved, dropped.size());
    for (const auto& name : dropped) std::printf(" %s", name.c_str());
    std::printf("\n");
    return problem.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "demo_straight_line: %s\n", e.what());
    return 1;
  }
}

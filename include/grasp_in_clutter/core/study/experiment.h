// One run of the paper's simulation study ("Simulation experiments"): the
// execution world of a random scene, the planning world of an uncertainty
// level, and OR or NR between them; and the CSV rows and summary of a study.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "grasp_in_clutter/core/base/robot_config.h"
#include "grasp_in_clutter/core/physics/world_model.h"
#include "grasp_in_clutter/core/physics/world_options.h"
#include "grasp_in_clutter/core/planning/planner_options.h"
#include "grasp_in_clutter/core/planning/replanning.h"
#include "grasp_in_clutter/core/scene/scene.h"
#include "grasp_in_clutter/core/scene/uncertainty.h"

namespace gic
{

struct RunSpec
{
  std::uint64_t scene_seed = 0;
  Uncertainty level;
  Strategy strategy = Strategy::kOnlineReplanning;
  // "scene_seed,level,planner", the key a resumed study skips.
  std::string key() const;
};

struct RunRecord
{
  RunSpec spec;
  RunResult result;
  bool success = false;  // stopped with the target in the pre-grasp region, nothing off the table
  double replan_s_sum = 0, replan_s_sumsq = 0;
};

// What the runs of a study share besides the planner: the size of the random
// scenes and the physics of the two worlds.
struct StudySetup
{
  // The paper's study: 15 other objects, one physics for both worlds.
  // Implicit, so that a WorldOptions reads as that study's setup.
  StudySetup(const WorldOptions& world) : planning_world(world), execution_world(world) {}  // NOLINT

  int other_objects = 15;       // experiment --objects
  bool difficult = false;       // experiment --difficult: the target behind a wall (random_scene.h)
  // experiment --scene: every run on this scene instead of a random one; its
  // scene_seed then seeds only the planning scene's errors and the noise.
  std::optional<Scene> scene;
  WorldOptions planning_world;  // --world-config: the planner's model
  WorldOptions execution_world; // --execution-world-config: the "real" world the plan runs in
  // --robot-config: the base controller's limits between the plan and the
  // execution world, as on the robot; nullopt applies commands as they are
  // (every study up to 475c82b).
  std::optional<BaseConfig> base = BaseConfig{};
};

// A run's two worlds: the random scene's truth with the execution world's
// physics, the planning scene of the level with the planning world's.
struct StudyWorlds
{
  Scene truth, planning;
  std::shared_ptr<const WorldModel> execution_model, planning_model;
};
StudyWorlds buildStudyWorlds(const RunSpec& spec, const StudySetup& setup);

// The planning world of scene_seed at the level is drawn with seed scene_seed;
// the execution noise and PBSTO's noise are seeded from it too, so a run is
// reproducible (up to the wall-clock times). A non-empty trace_dir gets the
// run's trace (RunTrace) as <trace_dir>/<scene>_<level>_<planner>.json.
RunRecord runExperiment(const RunSpec& spec, const StudySetup& setup, const PlannerOptions& planner,
                        const RunHooks& hooks = {}, const std::string& trace_dir = "");

// CSV: one header, one row per run.
std::string csvHeader();
std::string csvRow(const RunRecord& record);
// Rows of an existing results file, by key (an absent file is empty).
std::vector<RunRecord> readCsv(const std::string& path);

// Fig. 4a-d of the paper for each (level, planner): success rate; mean
// re-plans, execution cost of the successes and elapsed time of the
// successes, each with the half-width of a 95% confidence interval; and the
// initial-plan and re-plan times over all runs.
std::string summaryTable(const std::vector<RunRecord>& records);

}  // namespace gic

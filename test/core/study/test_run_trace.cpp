#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "grasp_in_clutter/core/scene/scene_file.h"
#include "grasp_in_clutter/core/study/run_trace.h"
#include "test_helpers.h"

namespace gic
{
namespace
{

// The trace names every back-off: when it came and the rule that made it
// (scripts/back_off_reasons.py reads them).
TEST(RunTrace, NamesEveryBackOffsActionAndRule)
{
  const Scene scene = loadSceneFile(std::string(GIC_SOURCE_DIR) + "/models/scenes/two_objects.yaml");
  const auto model = WorldModel::build(scene, test::worldOptions());
  RunTrace trace(scene, scene, 0.05, *model);
  RunResult result;
  result.outcome = Outcome::kTimedOut;
  result.back_offs = {{3, BackOffReason::kClutter}, {7, BackOffReason::kStuck}, {9, BackOffReason::kUnsafe},
                      {12, BackOffReason::kNotHeld}};
  const std::string path = ::testing::TempDir() + "/trace_back_offs.json";
  trace.write(path, "\"scene_seed\": 1", result, WorldState{}, scene);
  std::ifstream in(path);
  const std::string text(std::istreambuf_iterator<char>(in), {});
  EXPECT_NE(text.find("\"back_offs\": [{\"at_action\": 3, \"reason\": \"clutter\"}, {\"at_action\": 7, \"reason\": "
                      "\"stuck\"}, {\"at_action\": 9, \"reason\": \"unsafe\"}, {\"at_action\": 12, \"reason\": "
                      "\"not_held\"}]"),
            std::string::npos)
      << text.substr(0, 400);
  result.back_offs.clear();
  trace.write(path, "\"scene_seed\": 1", result, WorldState{}, scene);
  std::ifstream again(path);
  const std::string none(std::istreambuf_iterator<char>(again), {});
  EXPECT_NE(none.find("\"back_offs\": [],"), std::string::npos) << none.substr(0, 400);
}

// The trace keeps the sizes the planning world learnt beside those it began
// with (scripts/learnt_sizes.py compares them with the truth).
TEST(RunTrace, KeepsThePlanningWorldsLearntSizes)
{
  const Scene scene = loadSceneFile(std::string(GIC_SOURCE_DIR) + "/models/scenes/two_objects.yaml");
  const auto model = WorldModel::build(scene, test::worldOptions());
  RunTrace trace(scene, scene, 0.05, *model);
  Scene learnt = scene;
  ASSERT_EQ(learnt.objects[1].shape, Shape::kBox);
  learnt.objects[1].extent_x = 0.125;
  const std::string path = ::testing::TempDir() + "/trace_learnt.json";
  trace.write(path, "\"scene_seed\": 1", RunResult{}, WorldState{}, learnt);
  std::ifstream in(path);
  const std::string text(std::istreambuf_iterator<char>(in), {});
  const auto learnt_at = text.find("\"planning_objects_learnt\": [");
  ASSERT_NE(learnt_at, std::string::npos) << text.substr(0, 400);
  const std::string grown = "\"extent_x\": 0.125";
  EXPECT_NE(text.find(grown, learnt_at), std::string::npos) << text.substr(learnt_at, 400);
  EXPECT_EQ(text.find(grown), text.find(grown, learnt_at)) << "only the learnt sizes are grown";
}

}  // namespace
}  // namespace gic

// A nodelet given a malformed file or parameter does not start, and says why:
// each case loads one of our nodelets in this process through nodelet's own
// Loader (what a manager does), checks that the load fails, that nothing is
// left loaded, and that a FATAL log line names the file and the field (or the
// parameter). Logged lines are caught with a rosconsole appender, so there is
// no race with /rosout.
#include <gtest/gtest.h>
#include <nodelet/loader.h>
#include <ros/console.h>
#include <ros/ros.h>

#include <fstream>
#include <iterator>
#include <mutex>
#include <regex>
#include <string>
#include <vector>

namespace
{

class FatalLines : public ros::console::LogAppender
{
public:
  void log(ros::console::Level level, const char* text, const char*, const char*, int) override
  {
    if (level != ros::console::levels::Fatal) return;
    std::lock_guard<std::mutex> lock(mutex_);
    lines_.emplace_back(text);
  }
  std::vector<std::string> take()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::move(lines_);
  }

private:
  std::mutex mutex_;
  std::vector<std::string> lines_;
};

FatalLines* fatal = nullptr;

std::string writeFile(const std::string& name, const std::string& text)
{
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// Loads `type` as /<name> with the given private parameters already set and
// expects it to fail with one FATAL line that contains every word in `words`.
void expectStartRefused(const std::string& name, const std::string& type, const std::vector<std::string>& words)
{
  nodelet::Loader loader(false);
  fatal->take();
  EXPECT_FALSE(loader.load("/" + name, type, {}, {})) << type << " started with a bad input";
  EXPECT_TRUE(loader.listLoadedNodelets().empty());
  const std::vector<std::string> lines = fatal->take();
  ASSERT_EQ(lines.size(), 1u) << type << " did not log one FATAL line";
  EXPECT_NE(lines[0].find("/" + name), std::string::npos) << lines[0];
  for (const std::string& w : words)
    EXPECT_NE(lines[0].find(w), std::string::npos) << "missing '" << w << "' in: " << lines[0];
}

TEST(StartUp, PlannerWithAMalformedWorldFileNamesTheFileAndField)
{
  const std::string path = writeFile("bad_world.yaml", "physics:\n  timestep: -0.01\n");
  ros::param::set("/planner_bad_world/world_config", path);
  ASSERT_NO_FATAL_FAILURE(
      expectStartRefused("planner_bad_world", "grasp_in_clutter/planner", {path, "physics.timestep"}));
}

TEST(StartUp, PlannerWithABrokenPlannerFileNamesTheFile)
{
  const std::string path = writeFile("bad_planner.yaml", "pbsto: {samples: [8\n");  // not YAML
  ros::param::set("/planner_bad_yaml/planner_config", path);
  ASSERT_NO_FATAL_FAILURE(expectStartRefused("planner_bad_yaml", "grasp_in_clutter/planner", {path}));
}

TEST(StartUp, PlannerWithABadPlannerFieldNamesIt)
{
  std::ifstream in(std::string(GIC_SOURCE_DIR) + "/config/planner.yaml");
  const std::string good(std::istreambuf_iterator<char>(in), {});
  const std::string path =
      writeFile("bad_samples.yaml", std::regex_replace(good, std::regex("samples: 8"), "samples: zero"));
  ros::param::set("/planner_bad_field/planner_config", path);
  ASSERT_NO_FATAL_FAILURE(expectStartRefused("planner_bad_field", "grasp_in_clutter/planner", {path, "pbsto.samples"}));
}

TEST(StartUp, StateEstimatorWithAMalformedSceneNamesTheObjectField)
{
  const std::string path = writeFile("bad_scene.yaml",
                                     "table: {size_x: 0.6, size_y: 0.6}\n"
                                     "robot: {x: 0.0, y: -0.4, rotation: 1.57, gripper: 0.12}\n"
                                     "objects:\n"
                                     "  - {name: target, shape: cylinder, radius: -0.03, height: 0.05, mass: 0.4,\n"
                                     "     friction: 0.3, pose: {x: 0.0, y: 0.0, yaw: 0.0}}\n");
  ros::param::set("/estimator_bad_scene/scene_file", path);
  ASSERT_NO_FATAL_FAILURE(
      expectStartRefused("estimator_bad_scene", "grasp_in_clutter/state_estimator", {path, "radius"}));
}

TEST(StartUp, SimWorldWithAMissingSceneFileNamesIt)
{
  const std::string path = ::testing::TempDir() + "no_such_scene.yaml";
  ros::param::set("/sim_bad_scene/scene_file", path);
  ASSERT_NO_FATAL_FAILURE(expectStartRefused("sim_bad_scene", "grasp_in_clutter/sim_world", {path}));
}

TEST(StartUp, BaseControllerWithANegativeLimitNamesTheParameter)
{
  ros::param::set("/base_bad_limit/limits/max_linear", -1.0);
  ASSERT_NO_FATAL_FAILURE(
      expectStartRefused("base_bad_limit", "grasp_in_clutter/base_controller", {"/base_bad_limit/limits/max_linear"}));
}

TEST(StartUp, ParameterOfTheWrongTypeIsNamed)
{
  ros::param::set("/estimator_bad_type/timeout", std::string("soon"));
  ASSERT_NO_FATAL_FAILURE(expectStartRefused("estimator_bad_type", "grasp_in_clutter/state_estimator",
                                             {"/estimator_bad_type/timeout", "type"}));
}

// An empty prefix would give the stack's frames the rigid bodies' names,
// which the mocap drivers broadcast: two parents for each.
TEST(StartUp, AnEmptyFramePrefixIsRefusedNamingIt)
{
  ros::param::set("/estimator_no_prefix/frame_prefix", std::string(""));
  ASSERT_NO_FATAL_FAILURE(expectStartRefused("estimator_no_prefix", "grasp_in_clutter/state_estimator",
                                             {"/estimator_no_prefix/frame_prefix", "rigid bodies' names"}));
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_start_up");
  ros::NodeHandle nh;  // the master is up (rostest) before any nodelet loads
  FatalLines lines;
  fatal = &lines;
  ros::console::register_appender(&lines);
  const int result = RUN_ALL_TESTS();
  ros::console::deregister_appender(&lines);
  return result;
}

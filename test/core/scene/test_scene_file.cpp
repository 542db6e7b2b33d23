#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <regex>

#include "grasp_in_clutter/core/physics/world_model.h"
#include "grasp_in_clutter/core/scene/random_scene.h"
#include "grasp_in_clutter/core/scene/scene_file.h"
#include "test_helpers.h"

namespace gic
{
namespace
{

const std::string kGood = std::string(GIC_TEST_DATA) + "/good_scene.yaml";

std::string goodText()
{
  std::ifstream in(kGood);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The good scene with one piece of text replaced.
std::string edited(const std::string& from, const std::string& to)
{
  std::string text = goodText();
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(SceneFile, LoadsTheExample)
{
  const Scene s = loadSceneFile(kGood);
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].name, "target");
  EXPECT_EQ(s.objects[0].shape, Shape::kCylinder);
  EXPECT_DOUBLE_EQ(s.objects[0].radius, 0.037);
  EXPECT_EQ(s.objects[1].shape, Shape::kBox);
  EXPECT_DOUBLE_EQ(s.objects[1].extent_y, 0.035);
  EXPECT_DOUBLE_EQ(s.objects[1].pose.yaw, 0.3);
  EXPECT_DOUBLE_EQ(s.robot.gripper, 0.12);
}

TEST(SceneFile, RoundTripsExactly)
{
  for (std::uint64_t seed : {0u, 1u, 77u})
  {
    const Scene original = makeRandomScene(seed);
    const std::string text = sceneToYaml(original);
    const Scene back = parseScene(text, "round trip");
    EXPECT_EQ(sceneToYaml(back), text);
    for (size_t i = 0; i < original.objects.size(); ++i)
    {
      EXPECT_EQ(back.objects[i].pose.x, original.objects[i].pose.x);  // bit for bit
      EXPECT_EQ(back.objects[i].mass, original.objects[i].mass);
    }
  }
}

TEST(SceneFile, SavesAndLoadsAFile)
{
  const std::string path = ::testing::TempDir() + "/saved_scene.yaml";
  const Scene original = makeRandomScene(5);
  saveSceneFile(original, path);
  EXPECT_EQ(sceneToYaml(loadSceneFile(path)), sceneToYaml(original));
  std::remove(path.c_str());
}

TEST(SceneFile, MissingFieldIsNamed)
{
  test::expectInputError([] { parseScene(edited(" mass: 0.4,", ""), "f.yaml"); },
                         {"f.yaml", "objects[0].mass", "missing"});
  test::expectInputError([] { parseScene(edited("robot: {x: 0.0, ", "robot: {"), "f.yaml"); }, {"robot.x", "missing"});
}

TEST(SceneFile, WrongTypeIsNamed)
{
  test::expectInputError([] { parseScene(edited("mass: 0.5", "mass: heavy"), "f.yaml"); },
                         {"f.yaml", "objects[1].mass", "number"});
  test::expectInputError([] { parseScene(edited("pose: {x: 0.0, y: -0.1, yaw: 0.3}", "pose: 3"), "f.yaml"); },
                         {"objects[1].pose", "map"});
  test::expectInputError([] { parseScene(edited("objects:", "objects: 7\nunused:"), "f.yaml"); }, {"objects", "list"});
}

TEST(SceneFile, UnknownShapeIsNamed)
{
  test::expectInputError([] { parseScene(edited("shape: box", "shape: sphere"), "f.yaml"); },
                         {"objects[1].shape", "unknown shape 'sphere'"});
}

TEST(SceneFile, NegativeSizeAndMassAreRejected)
{
  test::expectInputError([] { parseScene(edited("radius: 0.037", "radius: -0.037"), "f.yaml"); },
                         {"objects[0] (target).radius", "positive"});
  test::expectInputError([] { parseScene(edited("mass: 0.5", "mass: -0.5"), "f.yaml"); },
                         {"objects[1] (object_1).mass", "positive"});
  test::expectInputError([] { parseScene(edited("height: 0.038", "height: 0"), "f.yaml"); },
                         {"objects[1] (object_1).height", "positive"});
}

TEST(SceneFile, NonFiniteNumbersAreRejected)
{
  test::expectInputError([] { parseScene(edited("friction: 0.3", "friction: .nan"), "f.yaml"); },
                         {"objects[0].friction", "finite"});
  test::expectInputError([] { parseScene(edited("y: -0.4", "y: -.inf"), "f.yaml"); }, {"robot.y", "finite"});
}

TEST(SceneFile, OverlappingObjectsAreRejected)
{
  test::expectInputError([] { parseScene(edited("pose: {x: 0.0, y: -0.1", "pose: {x: 0.0, y: -0.04"), "f.yaml"); },
                         {"f.yaml", "'target' and 'object_1' overlap"});
}

TEST(SceneFile, UnknownFieldIsAnError)
{
  test::expectInputError([] { parseScene(edited("mass: 0.5,", "mass: 0.5, colour: red,"), "f.yaml"); },
                         {"objects[1].colour", "unknown field"});
}

TEST(SceneFile, BrokenYamlAndMissingFileAreNamed)
{
  test::expectInputError([] { parseScene("objects: [ {name: a", "broken.yaml"); }, {"broken.yaml", "not valid YAML"});
  test::expectInputError([] { loadSceneFile("/nonexistent/scene.yaml"); }, {"/nonexistent/scene.yaml", "cannot open"});
}

TEST(SceneFile, MjcfThatMuJoCoRejectsIsNamed)
{
  WorldOptions options = test::worldOptions();
  options.models_dir = std::string(GIC_TEST_DATA) + "/broken_robot";
  test::expectInputError([&] { WorldModel::build(loadSceneFile(kGood), options); },
                         {"broken_robot/robot.xml", "MuJoCo rejected"});
  options.models_dir = std::string(GIC_TEST_DATA) + "/robot_without_sites";
  test::expectInputError([&] { WorldModel::build(loadSceneFile(kGood), options); },
                         {"robot_without_sites/robot.xml", "grasp_point", "not found"});
}

TEST(SceneFile, ExampleScenesInTheRepositoryLoad)
{
  for (const char* name : {"paper_seed_0.yaml", "two_objects.yaml"})
  {
    const std::string path = std::string(GIC_SOURCE_DIR) + "/models/scenes/" + name;
    EXPECT_NO_THROW(WorldModel::build(loadSceneFile(path), test::worldOptions(), path)) << path;
  }
}

// config/world.yaml with one value made bad: the error names the file and the field.
TEST(WorldOptionsFile, BadValueIsNamed)
{
  struct Case
  {
    const char *pattern, *replacement, *field;
  };
  for (const Case c : {Case{"timestep: [0-9.]+", "timestep: 0.5", "physics.timestep"},
                       Case{"servo_torque_limit: [0-9.]+", "servo_torque_limit: -1", "physics.servo_torque_limit"}})
  {
    const std::string path = ::testing::TempDir() + "/bad_world.yaml";
    std::ifstream in(std::string(GIC_SOURCE_DIR) + "/config/world.yaml");
    std::string text(std::istreambuf_iterator<char>(in), {});
    text = std::regex_replace(text, std::regex(c.pattern), c.replacement);
    std::ofstream(path) << text;
    test::expectInputError([&] { loadWorldOptions(path); }, {path, c.field, "between"});
    std::remove(path.c_str());
  }
}

// config/world_execution_unlike.yaml is an overlay: over config/world.yaml it
// changes the step, the contacts' stiffness and the table's friction and
// keeps the rest (the 200 N push limit among it); alone it lacks keys, named.
TEST(WorldOptionsFile, TheUnlikeExecutionWorldChangesOnlyWhatItGives)
{
  const std::string dir = std::string(GIC_SOURCE_DIR) + "/config/";
  const WorldOptions planner = loadWorldOptions(dir + "world.yaml");
  const WorldOptions unlike = loadWorldOptions(dir + "world_execution_unlike.yaml", &planner);
  EXPECT_EQ(unlike.physics.timestep, 0.005);
  EXPECT_EQ(unlike.physics.contact_timeconst, 0.02);
  EXPECT_EQ(unlike.physics.table_friction, 0.2);
  EXPECT_EQ(unlike.physics.servo_force_limit, planner.physics.servo_force_limit);
  EXPECT_EQ(unlike.physics.solver_iterations, planner.physics.solver_iterations);
  EXPECT_EQ(unlike.regions.pregrasp_half_length, planner.regions.pregrasp_half_length);
  test::expectInputError([&] { loadWorldOptions(dir + "world_execution_unlike.yaml"); },
                         {"world_execution_unlike.yaml", "physics.solver_iterations"});
}

}  // namespace
}  // namespace gic

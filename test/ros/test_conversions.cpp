// The ROS layer's world-state conversion: a message that contradicts the
// planning scene is reported, naming the object, never a crash.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <grasp_in_clutter/GraspInClutterAction.h>

#include "grasp_in_clutter/core/scene/random_scene.h"
#include "grasp_in_clutter/core/scene/scene_file.h"
#include "grasp_in_clutter/core/scene/uncertainty.h"
#include "grasp_in_clutter/ros/conversions.h"

namespace gic::ros_bridge
{
namespace
{

std::shared_ptr<const WorldModel> model()
{
  return WorldModel::build(makeRandomScene(0), loadWorldOptions(defaultConfigDir() + "/world.yaml"));
}

// A result nobody filled in (actionlib's for a superseded goal) is UNKNOWN,
// not a success.
TEST(ActionResult, ADefaultResultIsNoSuccess)
{
  const grasp_in_clutter::GraspInClutterResult empty;
  EXPECT_EQ(empty.outcome, grasp_in_clutter::GraspInClutterResult::UNKNOWN);
  EXPECT_NE(empty.outcome, grasp_in_clutter::GraspInClutterResult::SUCCEEDED);
  EXPECT_FALSE(empty.grasped);
}

TEST(Conversions, RoundTrip)
{
  const auto m = model();
  const WorldState x = m->initialState();
  WorldState back;
  std::string problem;
  ASSERT_TRUE(fromMessage(toMessage(x, *m, "table"), *m, back, problem)) << problem;
  EXPECT_TRUE(back.robot.isApprox(x.robot));
  EXPECT_TRUE(back.objects[5].position.isApprox(x.objects[5].position));
}

// A LoadScene request reaches every scene the study has: the paper's count
// for 0 objects, the difficult scene, and any level's planning world.
TEST(SceneRequests, ARequestGivesTheStudysScene)
{
  grasp_in_clutter::LoadScene::Request req;
  req.seed = 80003;
  const SceneRequest plain = sceneRequestOf(req);
  EXPECT_EQ(plain.other_objects, 15);
  EXPECT_EQ(plain.uncertainty, "none");
  EXPECT_EQ(sceneToYaml(sceneFrom(plain, true)), sceneToYaml(makeRandomScene(80003)));

  req.difficult = true;
  req.uncertainty = "x4";
  RandomSceneOptions difficult;
  difficult.difficult = true;
  const Scene truth = makeRandomScene(80003, difficult);
  EXPECT_EQ(sceneToYaml(sceneFrom(sceneRequestOf(req), false)), sceneToYaml(truth));
  EXPECT_EQ(sceneToYaml(sceneFrom(sceneRequestOf(req), true)),
            sceneToYaml(makePlanningScene(truth, parseUncertainty("x4"), 80003)));

  req.uncertainty = "x30";  // past what the table holds
  EXPECT_THROW(sceneFrom(sceneRequestOf(req), true), std::invalid_argument);
}

TEST(Conversions, AMissingObjectIsNamed)
{
  const auto m = model();
  auto msg = toMessage(m->initialState(), *m, "table");
  msg.objects.erase(msg.objects.begin() + 3);  // object_3
  WorldState x;
  std::string problem;
  EXPECT_FALSE(fromMessage(msg, *m, x, problem));
  EXPECT_NE(problem.find("object_3"), std::string::npos) << problem;
}

TEST(Conversions, AnExtraObjectIsIgnoredAndNonFiniteIsRefused)
{
  const auto m = model();
  auto msg = toMessage(m->initialState(), *m, "table");
  msg.objects.push_back(msg.objects.front());
  msg.objects.back().name = "stranger";
  WorldState x;
  std::string problem;
  EXPECT_TRUE(fromMessage(msg, *m, x, problem)) << problem;
  msg.objects[7].pose.position.x = std::nan("");
  EXPECT_FALSE(fromMessage(msg, *m, x, problem));
  EXPECT_NE(problem.find(m->scene().objects[7].name), std::string::npos) << problem;
  msg = toMessage(m->initialState(), *m, "table");
  msg.robot_rotation = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(fromMessage(msg, *m, x, problem));
  EXPECT_NE(problem.find("robot"), std::string::npos) << problem;
}

}  // namespace
}  // namespace gic::ros_bridge

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

// The difficult scenes (random_scene.h, options.difficult): the target at the
// back of the table behind a packed wall of the other objects.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "grasp_in_clutter/core/scene/random_scene.h"
#include "grasp_in_clutter/core/scene/scene_file.h"

namespace gic
{
namespace
{

// The study's committed set: seeds 80000-80029 (docs/study.md).
constexpr std::uint64_t kFirstSeed = 80000;
constexpr int kScenes = 30;

Scene difficultScene(std::uint64_t seed)
{
  RandomSceneOptions o;
  o.difficult = true;
  return makeRandomScene(seed, o);
}

// Half the width of an object's footprint across x.
double halfWidthAlongX(const ObjectSpec& o)
{
  if (o.shape == Shape::kCylinder) return o.radius;
  return 0.5 * (std::abs(o.extent_x * std::cos(o.pose.yaw)) + std::abs(o.extent_y * std::sin(o.pose.yaw)));
}

// How many objects between the robot and the target a finger pushed
// straight along +y (a band 1 cm wide centred on x = `line`) meets.
int objectsInTheWay(const Scene& s, double line)
{
  constexpr double kFingerHalfWidth = 0.005;
  const ObjectSpec& target = s.objects.front();
  int n = 0;
  for (size_t i = 1; i < s.objects.size(); ++i)
  {
    const ObjectSpec& o = s.objects[i];
    if (o.pose.y > s.robot.y && o.pose.y < target.pose.y &&
        std::abs(o.pose.x - line) < halfWidthAlongX(o) + kFingerHalfWidth)
      ++n;
  }
  return n;
}

// Every straight way to the target that a finger of the gripper's opening
// (0.12 m either side) could take meets the wall; the wall is two rows deep.
TEST(DifficultScene, AWallStandsBetweenTheRobotAndTheTarget)
{
  for (int k = 0; k < kScenes; ++k)
  {
    const Scene s = difficultScene(kFirstSeed + k);
    const ObjectSpec& target = s.objects.front();
    for (double dx = -0.12; dx <= 0.12; dx += 0.001)
      EXPECT_GE(objectsInTheWay(s, target.pose.x + dx), 1) << "seed " << kFirstSeed + k << ", x offset " << dx;
    int in_front = 0, second_row = 0;
    for (size_t i = 1; i < s.objects.size(); ++i)
    {
      in_front += s.objects[i].pose.y < target.pose.y && std::abs(s.objects[i].pose.x - target.pose.x) < 0.2;
      second_row += std::abs(s.objects[i].pose.y - 0.07) < 0.01;
    }
    EXPECT_GE(in_front, 8) << "seed " << kFirstSeed + k;
    EXPECT_GE(second_row, 4) << "seed " << kFirstSeed + k;
    EXPECT_GT(target.pose.y, 0.1) << "the target is at the back of the table";
  }
}

TEST(DifficultScene, ObjectsNeverOverlapAndStayOnTheTable)
{
  for (int k = 0; k < kScenes; ++k)
  {
    const Scene s = difficultScene(kFirstSeed + k);
    ASSERT_EQ(s.objects.size(), 16u);
    for (size_t i = 0; i < s.objects.size(); ++i)
    {
      EXPECT_LE(std::abs(s.objects[i].pose.x) + s.objects[i].boundingRadius(), 0.3);
      EXPECT_LE(std::abs(s.objects[i].pose.y) + s.objects[i].boundingRadius(), 0.3);
      for (size_t j = i + 1; j < s.objects.size(); ++j)
        EXPECT_FALSE(footprintsOverlap(s.objects[i], s.objects[j], 0.002))
            << "seed " << kFirstSeed + k << ": " << s.objects[i].name << " / " << s.objects[j].name;
    }
  }
}

TEST(DifficultScene, SameSeedSameSceneAndUnlikeTheRandomOne)
{
  EXPECT_EQ(sceneToYaml(difficultScene(kFirstSeed)), sceneToYaml(difficultScene(kFirstSeed)));
  EXPECT_NE(sceneToYaml(difficultScene(kFirstSeed)), sceneToYaml(makeRandomScene(kFirstSeed)));
}

}  // namespace
}  // namespace gic

// Scenes fuller than the paper's 15 objects (issue 30): random scenes of any
// size the table holds, MuJoCo's fixed contact buffers sized from the scene,
// and a scene file with more objects than fit refused.
#include <gtest/gtest.h>

#include <algorithm>

#include "grasp_in_clutter/core/physics/mjcf.h"
#include "grasp_in_clutter/core/physics/world.h"
#include "grasp_in_clutter/core/planning/straight_line.h"
#include "grasp_in_clutter/core/scene/random_scene.h"
#include "grasp_in_clutter/core/study/experiment.h"
#include "test_helpers.h"

namespace gic
{
namespace
{

Scene randomScene(std::uint64_t seed, int other_objects)
{
  RandomSceneOptions o;
  o.other_objects = other_objects;
  return makeRandomScene(seed, o);
}

TEST(DenseScenes, ThirtyObjectsArePlacedByThePapersRules)
{
  for (std::uint64_t seed = 0; seed < 5; ++seed)
  {
    const Scene s = randomScene(seed, 30);
    ASSERT_EQ(s.objects.size(), 31u);
    EXPECT_EQ(s.objects.back().name, "object_30");
    for (size_t i = 0; i < s.objects.size(); ++i)
      for (size_t j = i + 1; j < s.objects.size(); ++j)
        EXPECT_FALSE(footprintsOverlap(s.objects[i], s.objects[j], 0.002)) << seed;
    EXPECT_NO_THROW(validateScene(s, "random scene"));
  }
}

TEST(DenseScenes, MoreObjectsThanFitSayHowManyWerePlaced)
{
  try
  {
    randomScene(0, 200);
    FAIL() << "200 objects fitted on a 0.6 m table";
  }
  catch (const std::runtime_error& e)
  {
    const std::string m = e.what();
    EXPECT_NE(m.find("200 other objects do not fit"), std::string::npos) << m;
    EXPECT_NE(m.find("placed "), std::string::npos) << m;
    EXPECT_NE(m.find("fewer objects"), std::string::npos) << m;
  }
}

TEST(DenseScenes, ASceneFileWithMoreObjectsThanTheTableHoldsIsRefused)
{
  Scene s;
  for (int i = 0; i < 200; ++i)
    s.objects.push_back(test::box(i == 0 ? "target" : "object_" + std::to_string(i), 0.0, 0.0, 0.0, 0.05));
  try
  {
    validateScene(s, "full.yaml");
    FAIL() << "200 boxes on one table passed";
  }
  catch (const InputError& e)
  {
    const std::string m = e.what();
    EXPECT_NE(m.find("full.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("200 objects do not fit on the table"), std::string::npos) << m;
  }
}

TEST(DenseScenes, TheContactBuffersGrowWithTheScene)
{
  const PhysicsOptions physics = test::worldOptions().physics;
  const ContactBuffers b16 = contactBuffers(randomScene(0, 15), physics);
  const ContactBuffers b31 = contactBuffers(randomScene(0, 30), physics);
  EXPECT_EQ(b16.contacts, physics.contacts_per_object * 16 + kRobotContacts);
  EXPECT_GT(b31.contacts, b16.contacts);
  EXPECT_EQ(b31.rows, 4 * b31.contacts + kRobotRows);
  const auto model = WorldModel::build(randomScene(0, 30), test::worldOptions());
  EXPECT_EQ(model->model()->nconmax, b31.contacts);
  EXPECT_EQ(model->model()->njmax, b31.rows);
}

// The gripper pushed straight into a 30-object table for 6 s: no buffer
// warning, and the buffers were needed (MuJoCo's default of 100 contacts is
// exceeded). With buffers too small the same push is a problem, so the test
// would see a warning.
TEST(DenseScenes, AThirtyObjectSceneSettlesAndTakesAPushWithoutAWarning)
{
  for (int per_object : {12, 2})
  {
    WorldOptions options = test::worldOptions();
    options.physics.contacts_per_object = per_object;
    World world(WorldModel::build(randomScene(1, 30), options));
    StepResult settle = world.stepPhysics(Control::Zero(), world.worldModel().stepsFor(1.0));
    int most_contacts = 0;
    StepResult push = settle;
    const auto controls = straightLineControls(world.worldModel(), world.state(), 0, 6, 0.06, 1.0);
    for (const Control& u : controls)
      for (int s = 0; s < world.worldModel().stepsFor(1.0) && push.ok; ++s)
      {
        push = world.stepPhysics(u, 1);
        most_contacts = std::max(most_contacts, world.data()->ncon);
      }
    if (per_object == 12)
    {
      EXPECT_TRUE(settle.ok) << settle.problem;
      EXPECT_TRUE(push.ok) << push.problem;
      EXPECT_GT(most_contacts, 100) << "the default buffer would have done";
    }
    else
    {
      EXPECT_FALSE(settle.ok && push.ok) << "2 contacts per object never overflowed";
    }
  }
}

// A short OR goal on a 30-object scene: planned and run, no warning.
TEST(DenseScenes, AShortOnlineReplanningGoalRunsOnThirtyObjects)
{
  StudySetup setup(test::worldOptions());
  setup.other_objects = 30;
  PlannerOptions planner = test::shippedOptions(2);
  planner.replan.time_limit = 8.0;
  const RunRecord r = runExperiment({2, Uncertainty::medium(), Strategy::kOnlineReplanning}, setup, planner);
  EXPECT_NE(r.result.outcome, Outcome::kError) << r.result.message;
  EXPECT_EQ(r.result.message.find("warning"), std::string::npos) << r.result.message;
  EXPECT_GT(r.result.executed_actions, 0);
}

}  // namespace
}  // namespace gic

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "grasp_in_clutter/core/physics/world.h"
#include "grasp_in_clutter/core/physics/world_options.h"
#include "grasp_in_clutter/core/scene/random_scene.h"
#include "grasp_in_clutter/core/scene/scene_file.h"
#include "grasp_in_clutter/core/scene/uncertainty.h"

namespace gic
{
namespace
{

TEST(Uncertainty, LevelsParseAndScale)
{
  EXPECT_EQ(parseUncertainty("high").planning, 3.0);
  EXPECT_EQ(parseUncertainty("high").name, "high");
  EXPECT_DOUBLE_EQ(parseUncertainty("none").executionVelocityNoise(), 0.0);
  EXPECT_DOUBLE_EQ(parseUncertainty("low").executionVelocityNoise(), 0.003);
  EXPECT_DOUBLE_EQ(parseUncertainty("medium").executionVelocityNoise(), 0.006);
  EXPECT_DOUBLE_EQ(parseUncertainty("high").executionVelocityNoise(), 0.009);
  // Beyond high: multiples of low, together or apart.
  EXPECT_DOUBLE_EQ(parseUncertainty("x4").executionVelocityNoise(), 0.012);
  EXPECT_DOUBLE_EQ(parseUncertainty("x4").planning, 4.0);
  EXPECT_DOUBLE_EQ(parseUncertainty("p8e3").planning, 8.0);
  EXPECT_DOUBLE_EQ(parseUncertainty("p8e3").executionVelocityNoise(), 0.009);
  EXPECT_DOUBLE_EQ(parseUncertainty("p0e1.5").executionVelocityNoise(), 0.0045);
  // The footnotes' figures read as variances.
  EXPECT_DOUBLE_EQ(parseUncertainty("var-p2e0.1").executionVelocityNoise(), std::sqrt(0.0003));
  EXPECT_EQ(parseUncertainty("var-p2e0.1").reading, NoiseReading::kVariance);
  EXPECT_LT(parseUncertainty("high"), parseUncertainty("x4"));
}

// A bad level names itself and says what was wrong.
TEST(Uncertainty, ABadLevelIsRefusedNamingIt)
{
  for (const std::string bad : {"extreme", "x", "x-1", "xabc", "x4.5.1", "p4", "p4e", "pe3", "var-", "x1000", "var-x1e9",
                                 "x13", "p0e12.5", "var-low"})  // more Eq. (3) noise than a table holds
  {
    try
    {
      parseUncertainty(bad);
      ADD_FAILURE() << bad << " was accepted";
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find("'" + bad + "'"), std::string::npos) << e.what();
    }
  }
}

// A pose noise the table cannot hold is refused when the scene is made, naming
// the level and the table.
TEST(Uncertainty, ALevelPastWhatTheTableHoldsIsRefused)
{
  const Scene s = makeRandomScene(9);
  EXPECT_NO_THROW(makePlanningScene(s, parseUncertainty("p20e3"), 1));     // 0.1 m: 3 sd within 0.3 m
  EXPECT_NO_THROW(makePlanningScene(s, parseUncertainty("var-p2e0"), 1));  // sqrt(0.01) m, the same
  EXPECT_NO_THROW(makePlanningScene(s, parseUncertainty("p0e12"), 1));     // no planning noise at all
  for (const std::string past : {"p21e3", "var-p3e0", "p40e1"})
  {
    try
    {
      makePlanningScene(s, parseUncertainty(past), 1);
      ADD_FAILURE() << past << " was accepted";
    }
    catch (const std::invalid_argument& e)
    {
      const std::string what = e.what();
      EXPECT_NE(what.find("'" + past + "'"), std::string::npos) << what;
      EXPECT_NE(what.find("0.6 m x 0.6 m table"), std::string::npos) << what;
    }
  }
}

TEST(Uncertainty, NoUncertaintyPlansInTheExecutionWorld)
{
  const Scene s = makeRandomScene(9);
  EXPECT_EQ(sceneToYaml(makePlanningScene(s, Uncertainty::none(), 1)), sceneToYaml(s));
  EXPECT_EQ(sceneToYaml(makePlanningScene(s, parseUncertainty("p0e12"), 1)), sceneToYaml(s));
  EXPECT_DOUBLE_EQ(parseUncertainty("p0e12").executionVelocityNoise(), kMaxExecutionVelocityNoise);
}

TEST(Uncertainty, PlanningWorldIsDeterministic)
{
  const Scene s = makeRandomScene(9);
  EXPECT_EQ(sceneToYaml(makePlanningScene(s, Uncertainty::high(), 4)),
            sceneToYaml(makePlanningScene(s, Uncertainty::high(), 4)));
}

// The sample standard deviation of each perturbation matches the footnote's
// figure times the level's multiplier (read as a standard deviation).
TEST(Uncertainty, NoiseHasThePapersSpreadPerLevel)
{
  for (const Uncertainty& level : {Uncertainty::low(), Uncertainty::medium(), Uncertainty::high()})
  {
    const double m = level.planning;
    double dx = 0, dyaw = 0, dmass = 0, dheight = 0;
    int n = 0;
    for (std::uint64_t seed = 0; seed < 60; ++seed)
    {
      const Scene truth = makeRandomScene(seed);
      const Scene planning = makePlanningScene(truth, level, seed + 1000);
      for (size_t i = 0; i < truth.objects.size(); ++i, ++n)
      {
        dx += std::pow(planning.objects[i].pose.x - truth.objects[i].pose.x, 2);
        dyaw += std::pow(planning.objects[i].pose.yaw - truth.objects[i].pose.yaw, 2);
        dmass += std::pow(planning.objects[i].mass - truth.objects[i].mass, 2);
        dheight += std::pow(planning.objects[i].height - truth.objects[i].height, 2);
      }
    }
    // 960 samples: the sample standard deviation is within ~5% (2.2 sigma at 10%).
    EXPECT_NEAR(std::sqrt(dx / n), 0.005 * m, 0.1 * 0.005 * m) << level.name;
    EXPECT_NEAR(std::sqrt(dyaw / n), 0.005 * m, 0.1 * 0.005 * m);
    EXPECT_NEAR(std::sqrt(dmass / n), 0.01 * m, 0.1 * 0.01 * m);
    EXPECT_NEAR(std::sqrt(dheight / n), 0.005 * m, 0.1 * 0.005 * m);
  }
}

// The levels beyond high have the spread they claim. One heavy, tall object
// alone at the centre of the table, so that neither the guards (minimum
// sizes and masses, redraws off the table or onto a neighbour) nor the
// clutter bias the sample.
TEST(Uncertainty, LevelsBeyondHighHaveTheSpreadTheyClaim)
{
  struct Claim
  {
    std::string level;
    double position, mass, height;  // standard deviations [m, kg, m]
  };
  const std::vector<Claim> claims = {{"x4", 0.02, 0.04, 0.02},
                                     {"x12", 0.06, 0.12, 0.06},
                                     {"p8e1", 0.04, 0.08, 0.04},
                                     {"var-p1e0", std::sqrt(0.005), std::sqrt(0.01), std::sqrt(0.005)},
                                     {"var-p2e0", std::sqrt(0.01), std::sqrt(0.02), std::sqrt(0.01)}};
  RandomSceneOptions alone;
  alone.other_objects = 0;
  for (const Claim& claim : claims)
  {
    const Uncertainty level = parseUncertainty(claim.level);
    double dx = 0, dmass = 0, dheight = 0;
    constexpr int kSamples = 1000;
    for (int seed = 0; seed < kSamples; ++seed)
    {
      Scene truth = makeRandomScene(seed, alone);
      ObjectSpec& o = truth.objects.front();
      o.pose = {0.0, 0.0, 0.0};
      o.mass = 2.0;
      o.height = 0.5;
      const ObjectSpec p = makePlanningScene(truth, level, seed + 5000).objects.front();
      dx += std::pow(p.pose.x, 2);
      dmass += std::pow(p.mass - o.mass, 2);
      dheight += std::pow(p.height - o.height, 2);
    }
    // 1000 samples: within 10% is 4.5 sigma of the sample standard deviation.
    EXPECT_NEAR(std::sqrt(dx / kSamples), claim.position, 0.1 * claim.position) << claim.level;
    EXPECT_NEAR(std::sqrt(dmass / kSamples), claim.mass, 0.1 * claim.mass) << claim.level;
    EXPECT_NEAR(std::sqrt(dheight / kSamples), claim.height, 0.1 * claim.height) << claim.level;
  }
}

// kMaxExecutionVelocityNoise is what a table holds: with the robot standing
// still, Eq. (3) at the most leaves every object on the table for 30 s,
// while a quarter more slides some off it.
TEST(Uncertainty, ObjectsStandStillUpToTheMostEq3Noise)
{
  const WorldOptions physics = loadWorldOptions(defaultConfigDir() + "/world.yaml");
  const auto offTable = [&](double beta)
  {
    int off = 0;
    for (std::uint64_t seed = 70000; seed < 70003; ++seed)
    {
      const auto model = WorldModel::build(makeRandomScene(seed), physics);
      World world(model);
      world.setVelocityNoise(beta, seed);
      for (int second = 0; second < 30; ++second) world.step(Control::Zero(), 1.0);
      off += static_cast<int>(model->objectsOffTable(world.state()).size());
    }
    return off;
  };
  EXPECT_EQ(offTable(kMaxExecutionVelocityNoise), 0);
  EXPECT_GT(offTable(1.25 * kMaxExecutionVelocityNoise), 0);
}

TEST(Uncertainty, PlanningObjectsStayValid)
{
  for (std::uint64_t seed = 0; seed < 30; ++seed)
  {
    const Scene planning = makePlanningScene(makeRandomScene(seed), Uncertainty::high(), seed);
    for (const ObjectSpec& o : planning.objects)
    {
      EXPECT_GT(o.mass, 0.0);
      EXPECT_GT(o.friction, 0.0);
      EXPECT_GT(o.height, 0.0);
    }
    for (size_t i = 0; i < planning.objects.size(); ++i)
      for (size_t j = i + 1; j < planning.objects.size(); ++j)
        EXPECT_FALSE(footprintsOverlap(planning.objects[i], planning.objects[j]))
            << "seed " << seed << ": " << planning.objects[i].name << " / " << planning.objects[j].name;
  }
}

}  // namespace
}  // namespace gic

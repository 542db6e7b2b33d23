#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "grasp_in_clutter/core/planning/cost.h"
#include "test_helpers.h"

namespace gic
{
namespace
{

class CostTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    Scene s;
    s.objects = {test::cylinder("target", 0.0, 0.0), test::box("object_1", 0.1, 0.1),
                 test::box("object_2", 0.27, 0.0)};  // object_2 outside the 5 cm safe zone
    model_ = WorldModel::build(s, test::worldOptions());
    x_ = model_->initialState();
    // Gripper facing +y with its grasp point on the target.
    x_.robot << 0.0, -model_->gripper().grasp_point, M_PI / 2, 0.12;
  }
  std::shared_ptr<const WorldModel> model_;
  CostWeights weights_;
  WorldState x_;
};

TEST_F(CostTest, GoalIsZeroWithTheTargetAtTheGraspPoint)
{
  const CostModel cost(*model_, weights_, 0);
  EXPECT_NEAR(cost.goal(x_), 0.0, 1e-20);
  EXPECT_NEAR(cost.terminal(x_), 0.0, 1e-16);
}

// Our planning term for the fingers, off at weight 0 (the paper's cost)
// and counted as documented when on.
TEST_F(CostTest, PlanningTerminalAddsTheClutterBetweenTheFingers)
{
  WorldState crowded = x_;
  crowded.objects[1].position.head<2>() << 0.045, 0.0;  // a 4 cm box inside the left finger's sweep
  // It reaches 0.02 + 0.06 - 0.045 = 0.035 m across, less than along: 0.035^2.
  EXPECT_NEAR(model_->clutterBetweenFingers(crowded, 0), 0.035 * 0.035, 1e-12);
  CostWeights w = weights_;
  w.w_detour = 0.0;
  w.w_clear = 0.0;
  const CostModel paper(*model_, w, 0);
  EXPECT_EQ(paper.planningTerminal(crowded), paper.terminal(crowded));
  w.w_clear = 100000.0;
  const CostModel clear(*model_, w, 0);
  EXPECT_EQ(clear.planningTerminal(x_), clear.terminal(x_));  // object_1 is outside the fingers
  EXPECT_NEAR(clear.planningTerminal(crowded) - clear.terminal(crowded), 100000.0 * 0.035 * 0.035, 1e-9);
}

// How far the gripper must back off until no other object is between the
// fingers (feasibility.backoff_clear_distance): the fingertips past the
// neighbour's near side; 0 when only the target is there.
TEST_F(CostTest, BackOffToClearFingersPassesTheFingertipsBeyondTheNeighbour)
{
  EXPECT_EQ(model_->backOffToClearFingers(x_, 0), 0.0);  // object_1 is outside the fingers
  WorldState crowded = x_;
  crowded.objects[1].position.head<2>() << 0.045, 0.0;  // a 4 cm box beside the target: 3 to 7 cm along
  EXPECT_NEAR(model_->backOffToClearFingers(crowded, 0), model_->gripper().fingertips - 0.03, 1e-12);
  // With object_1 the target, the cylinder (3.5 cm radius, at the grasp point) is in the way.
  EXPECT_NEAR(model_->backOffToClearFingers(crowded, 1), model_->gripper().fingertips - 0.015, 1e-12);
}

TEST_F(CostTest, ClutterBeforeObjectIsAnotherObjectInLineNearerThePalm)
{
  EXPECT_FALSE(model_->clutterBeforeObject(x_, 0));  // object_1 is outside the fingers
  WorldState x = x_;
  x.robot[kRobotY] = -0.09;                        // the target 7.5 to 10.5 cm along the fingers, reaching between them
  x.objects[1].position.head<2>() << 0.0, -0.045;  // a 4 cm box 2.5 to 6.5 cm along, in line
  EXPECT_TRUE(model_->clutterBeforeObject(x, 0));
  EXPECT_FALSE(model_->clutterBeforeObject(x, 1)) << "the target is beyond the box, not before it";
  x.objects[1].position.x() = 0.06;  // between the fingers beside the target's line: 2 + 3.5 < 6 cm aside
  EXPECT_FALSE(model_->clutterBeforeObject(x, 0));
  x.objects[1].position.x() = 0.0;
  x.robot[kRobotY] = -0.2;  // neither reaches between the fingers
  EXPECT_FALSE(model_->clutterBeforeObject(x, 0));
}

// feasibility.clear_reach: a target just past the fingertips counts when it
// is within the reach, with the box caught at the grasp point pushing it.
TEST_F(CostTest, ClutterBeforeObjectCountsATargetWithinReachPastTheFingertips)
{
  WorldState x = x_;
  const double tips = model_->gripper().fingertips;
  const double radius = model_->scene().objects[0].radius;
  x.robot[kRobotY] = -(tips + radius + 0.01);  // the target's near side 1 cm past the fingertips
  x.objects[1].position.head<2>() << 0.0,
      x.robot[kRobotY] + model_->gripper().grasp_point;  // the box at the grasp point
  EXPECT_FALSE(model_->clutterBeforeObject(x, 0)) << "reach 0: the target has not entered the fingers";
  EXPECT_FALSE(model_->clutterBeforeObject(x, 0, 0.009)) << "1 cm out is beyond a 9 mm reach";
  EXPECT_TRUE(model_->clutterBeforeObject(x, 0, 0.011));
  x.objects[1].position.x() = 0.06;  // the box beside the target's line
  EXPECT_FALSE(model_->clutterBeforeObject(x, 0, 0.011));
}

TEST_F(CostTest, GoalCountsDistanceAndAngle)
{
  const CostModel cost(*model_, weights_, 0);
  WorldState x = x_;
  x.robot[kRobotY] -= 0.1;  // 10 cm straight back: d = 0.1, phi = 0
  EXPECT_NEAR(cost.goalDistance(x), 0.1, 1e-12);
  EXPECT_NEAR(cost.goalAngle(x), 0.0, 1e-12);
  EXPECT_NEAR(cost.goal(x), 0.01, 1e-12);
  x = x_;
  x.objects[0].position.x() = 0.03;  // 3 cm to the side of the grasp point
  const double reach = model_->gripper().grasp_point;
  EXPECT_NEAR(cost.goalDistance(x), 0.03, 1e-12);
  EXPECT_NEAR(cost.goalAngle(x), std::atan2(0.03, reach), 1e-12);  // seen from the palm centre
  EXPECT_NEAR(cost.goal(x), 0.03 * 0.03 + std::pow(std::atan2(0.03, reach), 2), 1e-12);
  CostWeights heavy = weights_;
  heavy.w_phi = 4.0;
  EXPECT_NEAR(CostModel(*model_, heavy, 0).goal(x), 0.03 * 0.03 + 4 * std::pow(std::atan2(0.03, reach), 2), 1e-12);
}

TEST_F(CostTest, DisturbanceIsSquaredMotionOfTheOthers)
{
  const CostModel cost(*model_, weights_, 0);
  WorldState next = x_;
  next.objects[1].position += Eigen::Vector3d(0.03, 0.04, 0.0);
  EXPECT_NEAR(cost.disturbance(x_, next), 0.0025, 1e-15);
  next.objects[0].position.x() += 0.2;  // the target may move freely
  EXPECT_NEAR(cost.disturbance(x_, next), 0.0025, 1e-15);
}

TEST_F(CostTest, EdgeCostOnlyForPushesOutsideTheSafeZone)
{
  const CostModel cost(*model_, weights_, 0);
  EXPECT_TRUE(cost.inSafeZone(x_.objects[1].position));
  EXPECT_FALSE(cost.inSafeZone(x_.objects[2].position));
  WorldState next = x_;
  EXPECT_EQ(cost.edge(x_, next), 0.0);    // at rest near the edge: nothing
  next.objects[1].position.x() += 0.002;  // pushed, but inside: nothing
  EXPECT_EQ(cost.edge(x_, next), 0.0);
  next.objects[2].position.x() += 0.002;  // pushed 2 mm outside: e^(1000 * 0.002) - 1
  EXPECT_NEAR(cost.edge(x_, next), std::exp(2.0) - 1.0, 1e-12);
  next.objects[2].position.x() += 10.0;  // far: huge but finite
  EXPECT_TRUE(std::isfinite(cost.edge(x_, next)));
}

TEST_F(CostTest, AccelerationAndWeightedStep)
{
  const Control a(0.04, 0.0, 0.1, 0.0), b(0.0, 0.04, 0.0, 0.0);
  EXPECT_NEAR(CostModel::acceleration(a, b), 0.04 * 0.04 * 2 + 0.01, 1e-15);
  const CostModel cost(*model_, weights_, 0);
  WorldState next = x_;
  next.objects[1].position.x() += 0.01;
  next.objects[2].position.x() += 0.001;
  EXPECT_NEAR(cost.step(a, b, x_, next),
              0.1 * CostModel::acceleration(a, b) + 800 * (1e-4 + 1e-6) + 1.0 * (std::exp(1.0) - 1.0), 1e-12);
}

// config/planner.yaml only restates shipped values: loading it gives the
// options' defaults, every setting the same.
TEST(PlannerOptionsFile, TheShippedFileIsTheDefaults)
{
  const PlannerOptions loaded = loadPlannerOptions(std::string(GIC_SOURCE_DIR) + "/config/planner.yaml");
  EXPECT_EQ(test::optionsText(loaded), test::optionsText(PlannerOptions{}));
  // And the paper's values where the paper gives them.
  EXPECT_EQ(loaded.cost.w_g, 10000);
  EXPECT_EQ(loaded.cost.w_d, 800);
  EXPECT_EQ(loaded.cost.k, 1000);
  EXPECT_EQ(loaded.cost.w_a, 0.1);
  EXPECT_EQ(loaded.pbsto.samples, 8);
  EXPECT_EQ(loaded.pbsto.min_steps, 2);
  EXPECT_EQ(loaded.replan.many_iterations, 50);
  EXPECT_EQ(loaded.replan.few_iterations, 1);
  EXPECT_EQ(loaded.replan.state_deviation_threshold, 0.5);
  EXPECT_EQ(loaded.replan.initial_actions, 6);
  EXPECT_EQ(loaded.replan.initial_speed, 0.04);
  EXPECT_FALSE(loaded.replan.overlap);  // the study is the paper's blocking Alg. 2
}

// Every key is optional: an empty file, or one section alone, is the
// defaults with what it sets.
TEST(PlannerOptionsFile, EveryKeyIsOptional)
{
  const std::string path = ::testing::TempDir() + "/planner_part.yaml";
  std::ofstream(path) << "";
  EXPECT_EQ(test::optionsText(loadPlannerOptions(path)), test::optionsText(PlannerOptions{}));
  std::ofstream(path) << "pbsto: {samples: 12}\napproach: {angles_deg: [45], avoid_failed_deg: 10}\n";
  const PlannerOptions o = loadPlannerOptions(path);
  EXPECT_EQ(o.pbsto.samples, 12);
  ASSERT_EQ(o.approach.angles.size(), 1u);
  EXPECT_EQ(o.approach.angles[0], radians(45));  // degrees in the file, radians in code
  EXPECT_EQ(o.approach.avoid_failed, radians(10));
  PlannerOptions expected;
  expected.pbsto.samples = 12;
  expected.approach.angles = {radians(45)};
  expected.approach.avoid_failed = radians(10);
  EXPECT_EQ(test::optionsText(o), test::optionsText(expected));
}

// A bad value or an unknown key names the file and the key.
TEST(PlannerOptionsFile, BadValuesAndUnknownKeysAreNamed)
{
  const std::string bad = ::testing::TempDir() + "/bad_planner.yaml";
  const auto expectRefused = [&](const std::string& text, std::initializer_list<std::string> fragments)
  {
    std::ofstream(bad) << text;
    test::expectInputError([&] { loadPlannerOptions(bad); }, fragments);
  };
  expectRefused("pbsto: {samples: 0}", {bad, "pbsto.samples", "at least 1"});
  expectRefused("cost: {w_d: lots}", {bad, "cost.w_d", "number"});
  expectRefused("cost: {w_d: -1}", {bad, "cost.w_d", "negative"});
  for (const char* angle : {"0", "90", "-120", "wide"})
    expectRefused(std::string("approach: {angles_deg: [") + angle + "]}", {bad, "approach.angles_deg[0]", "(-90, 90)"});
  for (const char* window : {"-5", "90"})
    expectRefused(std::string("approach: {avoid_failed_deg: ") + window + "}",
                  {bad, "approach.avoid_failed_deg", "[0, 90)"});
  expectRefused("replan: {fresh_line: often}", {bad, "replan.fresh_line", "true or false"});
  expectRefused("feasibility: {backoff_distance: -0.1}", {bad, "feasibility.backoff_distance", "negative"});
  expectRefused("pbsto: {update: sometimes}", {bad, "pbsto.update", "best or weighted"});
  expectRefused("replan: {initial_speed: 0}", {bad, "replan.initial_speed", "positive"});
  expectRefused("replan: {overlap_lead: 1.0}", {bad, "replan.overlap_lead", "control_duration"});
  expectRefused("replan: {overlap_lead: 0.3, overlap_lead_max: 0.2}", {bad, "replan.overlap_lead_max", "at least"});
  expectRefused("replan: {overlap_lead_max: 0.97}", {bad, "replan.overlap_lead_max", "control_duration"});
  // A lever that was removed is an unknown key now, as is a typo.
  expectRefused("pbsto: {settle_time: 0.2}", {bad, "pbsto.settle_time", "unknown field"});
  expectRefused("approach: {prefer_clear: true}", {bad, "approach.prefer_clear", "unknown field"});
  expectRefused("pbsto: {noise_scale: [1, 1, 1, 0]}", {bad, "pbsto.noise_scale", "unknown field"});
  expectRefused("replan: {many_iteration: 50}", {bad, "replan.many_iteration", "unknown field"});
  expectRefused("robust: {worlds: 3}", {bad, "robust", "unknown field"});
  expectRefused("pbsto: [8]", {bad, "pbsto", "map"});
}

// The one table of settings: no more than 40, and docs/planner.md's table
// is the table (on a mismatch the expected text is written out to paste).
TEST(PlannerSettings, AtMostFortyAndTheDocsTableIsTheTable)
{
  EXPECT_LE(plannerSettings().size(), 40u);
  std::ifstream in(std::string(GIC_SOURCE_DIR) + "/docs/planner.md");
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string begin = "<!-- settings table: plannerSettingsTable() -->\n", end = "<!-- end of the settings table -->";
  const size_t from = doc.find(begin), to = doc.find(end);
  ASSERT_NE(from, std::string::npos) << "docs/planner.md has no settings table";
  ASSERT_NE(to, std::string::npos);
  const std::string expected = plannerSettingsTable();
  if (doc.substr(from + begin.size(), to - from - begin.size()) != expected)
  {
    const std::string out = ::testing::TempDir() + "/settings_table.md";
    std::ofstream(out) << expected;
    ADD_FAILURE() << "docs/planner.md's settings table is not plannerSettingsTable(); the table is in " << out;
  }
}

// config/planner_paper.yaml switches off every lever of ours and nothing
// else: each lever's setting is off, and every other setting is the shipped one.
TEST(PlannerOptionsFile, PaperConfigSwitchesOffEveryLeverAndNothingElse)
{
  const PlannerOptions paper = test::paperOptions(0);
  PlannerOptions levers_off;  // the shipped options, each lever switched off by hand
  levers_off.cost.w_clear = 0.0;
  levers_off.cost.w_detour = 0.0;
  levers_off.approach.angles.clear();
  levers_off.approach.avoid_failed = 0.0;
  levers_off.feasibility.reject_unsafe = false;
  levers_off.feasibility.backoff_clear_distance = 0.0;
  levers_off.feasibility.stuck_replans = 0;
  levers_off.feasibility.clear_before_target = false;
  levers_off.pbsto.update = PbstoUpdate::kBestOfK;
  levers_off.pbsto.freeze_margin = 0.0;
  levers_off.replan.fresh_line = false;
  levers_off.replan.grasp_attempts = 1;
  levers_off.replan.size_growth = 0.0;
  EXPECT_EQ(test::optionsText(paper), test::optionsText(levers_off));
}

}  // namespace
}  // namespace gic

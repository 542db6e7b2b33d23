#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "grasp_in_clutter/core/planning/cost.h"
#include "test_helpers.h"

namespace gic {
namespace {

class CostTest : public ::testing::Test {
 protected:
  void SetUp() override {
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

TEST_F(CostTest, GoalIsZeroWithTheTargetAtTheGraspPoint) {
  const CostModel cost(*model_, weights_, 0);
  EXPECT_NEAR(cost.goal(x_), 0.0, 1e-20);
  EXPECT_NEAR(cost.terminal(x_), 0.0, 1e-16);
}

// Our two planning terms, each off at weight 0 (the paper's cost) and
// counted as documented when on.
TEST_F(CostTest, PlanningTerminalAddsClutterAndTargetDrift) {
  WorldState moved = x_;
  moved.objects[0].position.x() += 0.1;  // the target pushed 10 cm along x
  CostWeights w = weights_;
  w.w_clear = w.w_target = 0.0;
  const CostModel paper(*model_, w, 0);
  EXPECT_EQ(paper.planningTerminal(x_, moved), paper.terminal(moved));

  w.w_target = 10000.0;
  const CostModel drift(*model_, w, 0);
  EXPECT_NEAR(drift.planningTerminal(x_, moved) - drift.terminal(moved), 10000.0 * 0.01, 1e-9);
  EXPECT_EQ(drift.planningTerminal(x_, x_), drift.terminal(x_));

  w.w_target = 0.0;
  w.w_clear = 100000.0;
  const CostModel clear(*model_, w, 0);
  EXPECT_EQ(clear.planningTerminal(x_, x_), clear.terminal(x_));  // object_1 is outside the fingers
  WorldState crowded = x_;
  crowded.objects[1].position.head<2>() << 0.045, 0.0;  // a 4 cm box inside the left finger's sweep
  // It reaches 0.02 + 0.06 - 0.045 = 0.035 m across, less than along: 0.035^2.
  EXPECT_NEAR(model_->clutterBetweenFingers(crowded, 0), 0.035 * 0.035, 1e-12);
  EXPECT_NEAR(clear.planningTerminal(crowded, crowded) - clear.terminal(crowded), 100000.0 * 0.035 * 0.035, 1e-9);
}

// How far the gripper must back off until no other object is between the
// fingers (feasibility.backoff_clear_distance): the fingertips past the
// neighbour's near side; 0 when only the target is there.
TEST_F(CostTest, BackOffToClearFingersPassesTheFingertipsBeyondTheNeighbour) {
  EXPECT_EQ(model_->backOffToClearFingers(x_, 0), 0.0);  // object_1 is outside the fingers
  WorldState crowded = x_;
  crowded.objects[1].position.head<2>() << 0.045, 0.0;  // a 4 cm box beside the target: 3 to 7 cm along
  EXPECT_NEAR(model_->backOffToClearFingers(crowded, 0), model_->gripper().fingertips - 0.03, 1e-12);
  // With object_1 the target, the cylinder (3.5 cm radius, at the grasp point) is in the way.
  EXPECT_NEAR(model_->backOffToClearFingers(crowded, 1), model_->gripper().fingertips - 0.015, 1e-12);
}

TEST_F(CostTest, ClutterBeforeObjectIsAnotherObjectInLineNearerThePalm) {
  EXPECT_FALSE(model_->clutterBeforeObject(x_, 0));  // object_1 is outside the fingers
  WorldState x = x_;
  x.robot[kRobotY] = -0.09;  // the target 7.5 to 10.5 cm along the fingers, reaching between them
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
TEST_F(CostTest, ClutterBeforeObjectCountsATargetWithinReachPastTheFingertips) {
  WorldState x = x_;
  const double tips = model_->gripper().fingertips;
  const double radius = model_->scene().objects[0].radius;
  x.robot[kRobotY] = -(tips + radius + 0.01);  // the target's near side 1 cm past the fingertips
  x.objects[1].position.head<2>() << 0.0, x.robot[kRobotY] + model_->gripper().grasp_point;  // the box at the grasp point
  EXPECT_FALSE(model_->clutterBeforeObject(x, 0)) << "reach 0: the target has not entered the fingers";
  EXPECT_FALSE(model_->clutterBeforeObject(x, 0, 0.009)) << "1 cm out is beyond a 9 mm reach";
  EXPECT_TRUE(model_->clutterBeforeObject(x, 0, 0.011));
  x.objects[1].position.x() = 0.06;  // the box beside the target's line
  EXPECT_FALSE(model_->clutterBeforeObject(x, 0, 0.011));
}

// cost.w_before: w_before exactly when clutterBeforeObject holds; 0 at weight 0.
TEST_F(CostTest, BeforeTargetChargesWBeforeOnlyForClutterInLine) {
  WorldState x = x_;
  x.robot[kRobotY] = -0.09;
  x.objects[1].position.head<2>() << 0.0, -0.045;  // in line before the target (the test above)
  ASSERT_TRUE(model_->clutterBeforeObject(x, 0));
  CostWeights w = weights_;
  w.w_before = 1000.0;
  EXPECT_EQ(CostModel(*model_, w, 0).beforeTarget(x), 1000.0);
  EXPECT_EQ(CostModel(*model_, w, 0).beforeTarget(x_), 0.0) << "nothing before the target";
  EXPECT_EQ(CostModel(*model_, w, 1).beforeTarget(x), 0.0) << "object_1 as the target: nothing before it";
  w.w_before = 0.0;
  EXPECT_EQ(CostModel(*model_, w, 0).beforeTarget(x), 0.0) << "the paper's cost";
}

TEST_F(CostTest, GoalCountsDistanceAndAngle) {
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

TEST_F(CostTest, DisturbanceIsSquaredMotionOfTheOthers) {
  const CostModel cost(*model_, weights_, 0);
  WorldState next = x_;
  next.objects[1].position += Eigen::Vector3d(0.03, 0.04, 0.0);
  EXPECT_NEAR(cost.disturbance(x_, next), 0.0025, 1e-15);
  next.objects[0].position.x() += 0.2;  // the target may move freely
  EXPECT_NEAR(cost.disturbance(x_, next), 0.0025, 1e-15);
}

TEST_F(CostTest, EdgeCostOnlyForPushesOutsideTheSafeZone) {
  const CostModel cost(*model_, weights_, 0);
  EXPECT_TRUE(cost.inSafeZone(x_.objects[1].position));
  EXPECT_FALSE(cost.inSafeZone(x_.objects[2].position));
  WorldState next = x_;
  EXPECT_EQ(cost.edge(x_, next), 0.0);  // at rest near the edge: nothing
  next.objects[1].position.x() += 0.002;  // pushed, but inside: nothing
  EXPECT_EQ(cost.edge(x_, next), 0.0);
  next.objects[2].position.x() += 0.002;  // pushed 2 mm outside: e^(1000 * 0.002) - 1
  EXPECT_NEAR(cost.edge(x_, next), std::exp(2.0) - 1.0, 1e-12);
  next.objects[2].position.x() += 10.0;  // far: huge but finite
  EXPECT_TRUE(std::isfinite(cost.edge(x_, next)));
}

TEST_F(CostTest, AccelerationAndWeightedStep) {
  const Control a(0.04, 0.0, 0.1, 0.0), b(0.0, 0.04, 0.0, 0.0);
  EXPECT_NEAR(CostModel::acceleration(a, b), 0.04 * 0.04 * 2 + 0.01, 1e-15);
  const CostModel cost(*model_, weights_, 0);
  WorldState next = x_;
  next.objects[1].position.x() += 0.01;
  next.objects[2].position.x() += 0.001;
  EXPECT_NEAR(cost.step(a, b, x_, next),
              0.1 * CostModel::acceleration(a, b) + 800 * (1e-4 + 1e-6) + 1.0 * (std::exp(1.0) - 1.0), 1e-12);
}

TEST(PlannerOptionsFile, PaperValuesAndBadFieldsNamed) {
  const std::string path = std::string(GIC_SOURCE_DIR) + "/config/planner.yaml";
  const PlannerOptions o = loadPlannerOptions(path);
  EXPECT_EQ(o.cost.w_g, 10000);
  EXPECT_EQ(o.cost.w_d, 800);
  EXPECT_EQ(o.cost.k, 1000);
  EXPECT_EQ(o.cost.w_a, 0.1);
  EXPECT_EQ(o.pbsto.samples, 8);
  EXPECT_EQ(o.pbsto.min_steps, 2);
  EXPECT_EQ(o.replan.many_iterations, 50);
  EXPECT_EQ(o.replan.few_iterations, 1);
  EXPECT_EQ(o.replan.state_deviation_threshold, 0.5);
  EXPECT_EQ(o.replan.initial_actions, 6);
  EXPECT_EQ(o.replan.close_advance_speed, 0.0);
  EXPECT_EQ(o.replan.initial_speed, 0.04);

  std::ifstream in(path);
  std::string text(std::istreambuf_iterator<char>(in), {});
  const std::string bad = ::testing::TempDir() + "/bad_planner.yaml";
  std::ofstream(bad) << std::string(text).replace(text.find("samples: 8"), 10, "samples: 0");
  test::expectInputError([&] { loadPlannerOptions(bad); }, {bad, "pbsto.samples", "at least 1"});
  std::ofstream(bad) << std::string(text).replace(text.find("w_d: 800"), 8, "w_d: lots");
  test::expectInputError([&] { loadPlannerOptions(bad); }, {bad, "cost.w_d", "number"});
  EXPECT_EQ(o.approach.angles.size(), 4u);
  EXPECT_NEAR(o.approach.angles[1], M_PI / 6.0, 1e-12);  // degrees in the file, radians in code
  for (const char* angle : {"0", "90", "-120", "wide"}) {
    std::ofstream(bad) << std::string(text).replace(text.find("angles_deg: [-30,"), 18,
                                                    std::string("angles_deg: [") + angle + ",");
    test::expectInputError([&] { loadPlannerOptions(bad); }, {bad, "approach.angles_deg[0]", "(-90, 90)"});
  }
  EXPECT_NEAR(o.approach.avoid_failed, 20.0 * M_PI / 180.0, 1e-12);
  EXPECT_TRUE(o.approach.prefer_clear);
  EXPECT_FALSE(o.approach.clear_along_approach);  // measured with clear_needs_open_side only (README)
  EXPECT_FALSE(o.feasibility.clear_needs_open_side);  // measured: loses 20 of 332 OR runs (README)
  std::ofstream(bad) << std::string(text).replace(text.find("clear_along_approach: false"), 27,
                                                  "clear_along_approach: 1cm");
  test::expectInputError([&] { loadPlannerOptions(bad); }, {bad, "approach.clear_along_approach"});
  std::ofstream(bad) << std::string(text).replace(text.find("clear_needs_open_side: false"), 28,
                                                  "clear_needs_open_side: some");
  test::expectInputError([&] { loadPlannerOptions(bad); }, {bad, "feasibility.clear_needs_open_side"});
  EXPECT_FALSE(o.feasibility.clear_when_off_course);  // measured (README)
  EXPECT_FALSE(o.feasibility.stuck_plan_in_place);    // measured (README)
  EXPECT_FALSE(o.replan.warm_start_to_goal);          // measured (README)
  for (const char* key : {"feasibility.clear_when_off_course", "feasibility.stuck_plan_in_place",
                          "replan.warm_start_to_goal"}) {
    const std::string field = std::string(key).substr(std::string(key).find('.') + 1);
    const std::string was = field + ": false";
    std::ofstream(bad) << std::string(text).replace(text.find(was), was.size(), field + ": maybe");
    test::expectInputError([&] { loadPlannerOptions(bad); }, {bad, key});
  }
  std::ofstream(bad) << std::string(text).replace(text.find("prefer_clear: true"), 18, "prefer_clear: often");
  test::expectInputError([&] { loadPlannerOptions(bad); }, {bad, "approach.prefer_clear"});
  for (const char* window : {"-5", "90", "wide"}) {
    std::ofstream(bad) << std::string(text).replace(text.find("avoid_failed_deg: 20"), 20,
                                                    std::string("avoid_failed_deg: ") + window);
    test::expectInputError([&] { loadPlannerOptions(bad); },
                           {bad, "approach.avoid_failed_deg", window[0] == 'w' ? "number" : "[0, 90)"});
  }
  EXPECT_EQ(o.pbsto.settle_overlap_depth, 0.0);
  std::ofstream(bad) << std::string(text).replace(text.find("settle_overlap_depth: 0.0"), 25,
                                                  "settle_overlap_depth: -0.005");
  test::expectInputError([&] { loadPlannerOptions(bad); }, {bad, "pbsto.settle_overlap_depth", "negative"});
  std::ofstream(bad) << std::string(text).replace(text.find("push_limit: 0 "), 13, "push_limit: -1");
  test::expectInputError([&] { loadPlannerOptions(bad); }, {bad, "feasibility.push_limit", "negative"});
  std::ofstream(bad) << std::string(text).replace(text.find("clear_attempts: 0 "), 17, "clear_attempts: -1");
  test::expectInputError([&] { loadPlannerOptions(bad); }, {bad, "feasibility.clear_attempts", "at least 0"});
  std::ofstream(bad) << std::string(text).replace(text.find("clear_reach: 0.03"), 17, "clear_reach: -0.1");
  test::expectInputError([&] { loadPlannerOptions(bad); }, {bad, "feasibility.clear_reach", "negative"});
  EXPECT_EQ(o.feasibility.clear_target_margin, 0.0);
  std::ofstream(bad) << std::string(text).replace(text.find("clear_target_margin: 0 "), 22,
                                                  "clear_target_margin: -1");
  test::expectInputError([&] { loadPlannerOptions(bad); }, {bad, "feasibility.clear_target_margin", "negative"});
  std::ofstream(bad) << std::string(text).replace(text.find("clear_once_per_side: false"), 26,
                                                  "clear_once_per_side: twice");
  test::expectInputError([&] { loadPlannerOptions(bad); }, {bad, "feasibility.clear_once_per_side"});
  std::ofstream(bad) << std::string(text).replace(text.find("clear_repeat_distance: 0 "), 24,
                                                  "clear_repeat_distance: -1");
  test::expectInputError([&] { loadPlannerOptions(bad); }, {bad, "feasibility.clear_repeat_distance", "negative"});
  for (const char* turn : {"0", "200", "round"}) {
    std::ofstream(bad) << std::string(text).replace(text.find("close_turns_deg: []"), 19,
                                                    std::string("close_turns_deg: [") + turn + "]");
    test::expectInputError([&] { loadPlannerOptions(bad); }, {bad, "replan.close_turns_deg[0]", "[-180, 180]"});
  }
  EXPECT_FALSE(o.replan.overlap);  // the study is the paper's blocking Alg. 2
  std::ofstream(bad) << std::string(text).replace(text.find("overlap_lead: 0.3"), 17, "overlap_lead: 1.0");
  test::expectInputError([&] { loadPlannerOptions(bad); }, {bad, "replan.overlap_lead", "control_duration"});
}

// config/planner_paper.yaml is config/planner.yaml with our levers off:
// every other line the same, and the levers off when read.
TEST(PlannerOptionsFile, PaperConfigIsTheDefaultsWithEveryLeverOff) {
  const std::string dir = std::string(GIC_SOURCE_DIR) + "/config/";
  const PlannerOptions paper = loadPlannerOptions(dir + "planner_paper.yaml");
  EXPECT_EQ(paper.cost.w_clear, 0.0);
  EXPECT_EQ(paper.cost.w_target, 0.0);
  EXPECT_EQ(paper.cost.w_before, 0.0);
  EXPECT_FALSE(paper.goal.clear_between_fingers);
  EXPECT_FALSE(paper.feasibility.reject_unsafe);
  EXPECT_EQ(paper.robust.worlds, 0);
  EXPECT_EQ(paper.pbsto.update, PbstoUpdate::kBestOfK);
  EXPECT_EQ(paper.replan.grasp_attempts, 1);
  EXPECT_EQ(paper.pbsto.fine_samples, 0);
  EXPECT_EQ(paper.feasibility.stuck_replans, 0);
  EXPECT_EQ(paper.feasibility.push_limit, 0.0);
  EXPECT_TRUE(paper.approach.angles.empty());
  EXPECT_EQ(paper.approach.avoid_failed, 0.0);
  EXPECT_FALSE(paper.approach.prefer_clear);
  EXPECT_EQ(paper.pbsto.settle_time, 0.0);
  EXPECT_EQ(paper.pbsto.settle_overlap_depth, 0.0);
  EXPECT_EQ(paper.pbsto.max_speed, 0.0);
  EXPECT_EQ(paper.replan.velocity_window, 0.0);
  EXPECT_FALSE(paper.replan.fresh_line);
  EXPECT_TRUE(paper.replan.close_turns.empty());
  EXPECT_EQ(paper.feasibility.backoff_clear_distance, 0.0);
  EXPECT_FALSE(paper.feasibility.clear_before_target);
  EXPECT_EQ(paper.feasibility.clear_attempts, 0);
  EXPECT_EQ(paper.feasibility.clear_reach, 0.0);
  EXPECT_EQ(paper.feasibility.clear_target_margin, 0.0);
  EXPECT_FALSE(paper.feasibility.clear_once_per_side);
  EXPECT_EQ(paper.feasibility.clear_repeat_distance, 0.0);
  EXPECT_FALSE(paper.approach.clear_along_approach);
  EXPECT_FALSE(paper.feasibility.clear_needs_open_side);
  EXPECT_FALSE(paper.feasibility.clear_when_off_course);
  EXPECT_FALSE(paper.feasibility.stuck_plan_in_place);
  EXPECT_FALSE(paper.replan.warm_start_to_goal);
  const char* levers[] = {"angles_deg:", "settle_time:", "settle_overlap_depth:", "w_clear:", "w_target:", "w_before:", "clear_between_fingers:",
                          "reject_unsafe:", "worlds:", "update:", "grasp_attempts:", "fine_samples:",
                          "stuck_replans:", "push_limit:", "fresh_line:", "close_turns_deg:",
                          "backoff_clear_distance:", "clear_before_target:", "  velocity_window:",
                          "avoid_failed_deg:", "prefer_clear:", "clear_reach:", "clear_target_margin:", "clear_once_per_side:", "clear_repeat_distance:",
                          "clear_along_approach:", "clear_needs_open_side:", "clear_when_off_course:",
                          "stuck_plan_in_place:", "warm_start_to_goal:"};
  auto lines = [](const std::string& path) {
    std::ifstream in(path);
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);)
      if (!line.empty() && line[0] != '#') out.push_back(line);
    return out;
  };
  const auto ours = lines(dir + "planner.yaml"), theirs = lines(dir + "planner_paper.yaml");
  ASSERT_EQ(ours.size(), theirs.size());
  for (size_t i = 0; i < ours.size(); ++i) {
    bool lever = false;
    for (const char* key : levers) lever |= ours[i].find(key) != std::string::npos;
    if (!lever) EXPECT_EQ(ours[i], theirs[i]);
  }
}

}  // namespace
}  // namespace gic

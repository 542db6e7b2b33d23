#include <gtest/gtest.h>

#include <cmath>

#include "grasp_in_clutter/core/planning/fresh_start.h"
#include "grasp_in_clutter/core/planning/straight_line.h"
#include "grasp_in_clutter/core/scene/scene_file.h"
#include "test_helpers.h"

namespace gic {
namespace {

constexpr double kDeg = M_PI / 180.0;

// two_objects: the gripper 40 cm before the target, facing it (+y), so the
// straight line arrives at 90 degrees and each approach path at 90 + angle.
struct Fixture {
  Fixture() : model(WorldModel::build(loadSceneFile(std::string(GIC_SOURCE_DIR) + "/models/scenes/two_objects.yaml"),
                                      test::worldOptions())),
              x(model->initialState()) {
    o.approach.angles = {-30 * kDeg, 30 * kDeg, -60 * kDeg, 60 * kDeg};
    o.approach.avoid_failed = 20 * kDeg;
  }
  std::shared_ptr<const WorldModel> model;
  WorldState x;
  PlannerOptions o;
};

// The heading a sequence arrives at, if nothing is in the way.
double arrival(const WorldState& x, const std::vector<Control>& controls, double dt) {
  double heading = x.robot[kRobotRotation];
  for (const Control& u : controls) heading += u[kRobotRotation] * dt;
  return std::remainder(heading, 2.0 * M_PI);
}

TEST(FailedApproaches, ASideIsBlockedWithinTheWindowAcrossPlusMinusPi) {
  FailedApproaches failed(20 * kDeg);
  EXPECT_FALSE(failed.blocks(0.0));
  failed.remember(179 * kDeg);
  EXPECT_TRUE(failed.blocks(179 * kDeg));
  EXPECT_TRUE(failed.blocks(-175 * kDeg));  // 6 degrees away, across the cut at 180
  EXPECT_FALSE(failed.blocks(150 * kDeg));
  FailedApproaches off(0.0);
  off.remember(0.0);
  EXPECT_FALSE(off.blocks(0.0));
  EXPECT_TRUE(off.headings().empty());
}

// Both positions: the straight line failed. On, the plan afresh starts from
// the first approach path (-30 degrees) and the straight line is not among
// its sequences; off, the straight line comes first as in the paper.
TEST(FreshStart, LeavesOutTheSideThatFailedOnlyWhenAsked) {
  Fixture f;
  const double dt = f.o.pbsto.control_duration;
  for (double window : {0.0, 20 * kDeg}) {
    FailedApproaches failed(window);
    failed.remember(M_PI / 2);
    const FreshStart start = freshStart(*f.model, f.x, 0, f.o, false, failed);
    if (window == 0.0) {
      EXPECT_NEAR(arrival(f.x, start.first, dt), M_PI / 2, 1e-9);
      EXPECT_EQ(start.first, initialLine(*f.model, f.x, 0, f.o));
      EXPECT_EQ(start.others.size(), 4u);
      continue;
    }
    EXPECT_NEAR(arrival(f.x, start.first, dt), 60 * kDeg, 1e-9);
    ASSERT_EQ(start.others.size(), 3u);
    for (const auto& others : start.others)
      EXPECT_GT(std::abs(arrival(f.x, others, dt) - M_PI / 2), 20 * kDeg);
    EXPECT_FALSE(failed.exhausted());
  }
}

// Every side on offer has failed: all are offered again, the memory is
// cleared and the run is told to go through the clutter (exhausted), after
// which nothing more is remembered.
TEST(FreshStart, EverySideFailedOffersAllAndTheRunGoesThrough) {
  Fixture f;
  FailedApproaches failed(f.o.approach.avoid_failed);
  for (double angle : {0.0, -30.0, 30.0, -60.0, 60.0}) failed.remember(M_PI / 2 + angle * kDeg);
  const FreshStart start = freshStart(*f.model, f.x, 0, f.o, false, failed);
  EXPECT_EQ(start.first, initialLine(*f.model, f.x, 0, f.o));
  EXPECT_EQ(start.others.size(), 4u);
  EXPECT_TRUE(failed.exhausted());
  EXPECT_TRUE(failed.headings().empty());
  failed.remember(M_PI / 2);
  EXPECT_TRUE(failed.headings().empty());
}

// After a push (skip_straight) the straight line is left out whatever the
// memory holds, as before the memory existed; with no approach paths it is
// all there is and stays.
TEST(FreshStart, APushLeavesOutTheStraightLine) {
  Fixture f;
  const double dt = f.o.pbsto.control_duration;
  FailedApproaches failed(0.0);
  const FreshStart pushed = freshStart(*f.model, f.x, 0, f.o, true, failed);
  EXPECT_NEAR(arrival(f.x, pushed.first, dt), 60 * kDeg, 1e-9);
  EXPECT_EQ(pushed.others.size(), 3u);
  f.o.approach.angles.clear();
  const FreshStart only = freshStart(*f.model, f.x, 0, f.o, true, failed);
  EXPECT_EQ(only.first, initialLine(*f.model, f.x, 0, f.o));
  EXPECT_TRUE(only.others.empty());
}

// approach.prefer_clear, both positions. The neighbour touches the target
// beside the straight line's side (60 degrees round from it, 6 cm centre to
// centre): at the goal poses of the straight line and of the paths turned by
// -30, 30 and 60 degrees it is in line before the target; only the path
// turned by -60 (arriving at 30 degrees) is clear of it.
TEST(FreshStart, LeavesOutTheSidesWithClutterBeforeTheTargetOnceTheRunMetClutter) {
  Fixture f;
  const double dt = f.o.pbsto.control_duration;
  auto neighbourAt = [&](double side_deg, double distance) {
    WorldState x = f.x;
    x.objects[1].position.x() = distance * std::cos(side_deg * kDeg);
    x.objects[1].position.y() = distance * std::sin(side_deg * kDeg);
    return x;
  };
  const WorldState beside = neighbourAt(-60.0, 0.06);
  for (bool on : {false, true}) {
    f.o.approach.prefer_clear = on;
    FailedApproaches failed(f.o.approach.avoid_failed);
    const FreshStart untouched = freshStart(*f.model, beside, 0, f.o, false, failed);
    EXPECT_EQ(untouched.first, initialLine(*f.model, beside, 0, f.o)) << "nothing remembered: as without";
    EXPECT_EQ(untouched.others.size(), 4u);
    failed.remember(-M_PI / 2);  // a side far from every one on offer
    const FreshStart start = freshStart(*f.model, beside, 0, f.o, false, failed);
    if (!on) {
      EXPECT_EQ(start.first, initialLine(*f.model, beside, 0, f.o));
      EXPECT_EQ(start.others.size(), 4u);
      continue;
    }
    EXPECT_NEAR(arrival(beside, start.first, dt), 30 * kDeg, 1e-9);
    EXPECT_TRUE(start.others.empty());
    EXPECT_FALSE(failed.exhausted());
  }
  // Touching it on the straight line's side, the neighbour is before the
  // target at every goal pose on offer: all are offered, as without.
  const WorldState before = neighbourAt(-90.0, 0.06);
  FailedApproaches failed(f.o.approach.avoid_failed);
  failed.remember(-M_PI / 2);
  const FreshStart all = freshStart(*f.model, before, 0, f.o, false, failed);
  EXPECT_EQ(all.first, initialLine(*f.model, before, 0, f.o));
  EXPECT_EQ(all.others.size(), 4u);
}

// approach.clear_along_approach, both positions. two_objects' box stands
// 10 cm before the target on the straight line: at that side's goal pose it
// is behind the palm, but 4 to 7 cm farther back, on the way in, it is
// between the fingers before the target. The side arriving at 0 degrees
// (from -x) passes clear of it either way.
TEST(FreshStart, ASideWithClutterMetOnTheWayInIsClearOnlyAtTheGoalPoseUnlessAsked) {
  Fixture f;
  f.o.feasibility.clear_reach = 0.0;
  for (bool along : {false, true}) {
    f.o.approach.clear_along_approach = along;
    EXPECT_EQ(sideIsClear(*f.model, f.x, 0, M_PI / 2, f.o), !along) << along;
    EXPECT_TRUE(sideIsClear(*f.model, f.x, 0, 0.0, f.o)) << along;
  }
}

// feasibility.clear_target_margin, both positions: the box moved 3 cm
// across the fingers overlaps the 4 cm target's line by 5 mm (1.5 + 2 cm
// half-widths), so it is in line before the target as estimated; with the
// target taken 1 cm narrower it is beside it, and the run goes on.
TEST(BackOffFromClutter, ANeighbourJustInLineCountsOnlyWithTheTargetAsEstimated) {
  const auto model = WorldModel::build(test::boxBeforeTheTarget(), test::worldOptions());
  WorldState x = model->initialState();
  x.objects[1].position.x() = 0.03;
  PlannerOptions o;
  o.feasibility.clear_before_target = true;
  for (double margin : {0.0, 0.004, 0.01}) {
    o.feasibility.clear_target_margin = margin;
    EXPECT_EQ(backOffFromClutter(*model, o, x, 0, {}, FailedApproaches(20 * kDeg)), margin < 0.005) << margin;
  }
  x.objects[1].position.x() = 0.0;  // squarely in line: a margin does not hide it
  EXPECT_TRUE(backOffFromClutter(*model, o, x, 0, {}, FailedApproaches(20 * kDeg)));
}

// n earlier back-offs from far away (none repeats this state).
std::vector<WorldState> elsewhere(int n) {
  WorldState far;
  far.robot << 1.0, 1.0, 0.0, 0.12;
  far.objects.assign(2, ObjectPose{});
  return std::vector<WorldState>(n, far);
}

// backOffFromClutter: a 3 cm box between the fingers before the target,
// the gripper at 90 degrees. feasibility.clear_once_per_side, both
// positions: with this side failed before, on goes through and off backs
// off again; another side failed leaves both backing off. The lever's other
// limits (off, clear_attempts, every side failed) go through too.
TEST(BackOffFromClutter, OnASideThatFailedBeforeGoesThroughOnlyWhenAsked) {
  const auto model = WorldModel::build(test::boxBeforeTheTarget(), test::worldOptions());
  const WorldState x = model->initialState();
  ASSERT_TRUE(model->clutterBeforeObject(x, 0));
  PlannerOptions o;
  o.feasibility.clear_before_target = true;
  for (bool once : {false, true}) {
    o.feasibility.clear_once_per_side = once;
    FailedApproaches failed(20 * kDeg);
    EXPECT_TRUE(backOffFromClutter(*model, o, x, 0, elsewhere(0), failed)) << once << ": nothing failed yet";
    failed.remember(135 * kDeg);
    EXPECT_TRUE(backOffFromClutter(*model, o, x, 0, elsewhere(1), failed)) << once << ": another side failed";
    failed.remember(95 * kDeg);
    EXPECT_EQ(backOffFromClutter(*model, o, x, 0, elsewhere(2), failed), !once) << once << ": this side failed before";
  }
  o.feasibility.clear_once_per_side = false;
  FailedApproaches failed(20 * kDeg);
  o.feasibility.clear_attempts = 2;
  EXPECT_FALSE(backOffFromClutter(*model, o, x, 0, elsewhere(2), failed)) << "past clear_attempts";
  EXPECT_TRUE(backOffFromClutter(*model, o, x, 0, elsewhere(1), failed));
  failed.exhaust();
  EXPECT_FALSE(backOffFromClutter(*model, o, x, 0, elsewhere(1), failed)) << "every side failed";
  o.feasibility.clear_before_target = false;
  EXPECT_FALSE(backOffFromClutter(*model, o, x, 0, {}, FailedApproaches(0.0))) << "the lever off";
}

// feasibility.clear_repeat_distance, both positions: an earlier back-off
// from this very state. On (2 cm, 10 degrees) the run goes through; off it
// backs off again. A back-off from 3 cm back, or turned by 15 degrees, or
// with the target 1.5 cm elsewhere, is not a repeat.
TEST(BackOffFromClutter, FromWhereAnEarlierOneStartedGoesThroughOnlyWhenAsked) {
  const auto model = WorldModel::build(test::boxBeforeTheTarget(), test::worldOptions());
  const WorldState x = model->initialState();
  PlannerOptions o;
  o.feasibility.clear_before_target = true;
  const FailedApproaches failed(0.0);
  EXPECT_TRUE(backOffFromClutter(*model, o, x, 0, {x}, failed)) << "off";
  o.feasibility.clear_repeat_distance = 0.02;
  EXPECT_FALSE(backOffFromClutter(*model, o, x, 0, {x}, failed)) << "on: the same state";
  WorldState back = x, turned = x, pushed = x;
  back.robot[kRobotY] -= 0.03;
  turned.robot[kRobotRotation] += 15 * kDeg;
  pushed.objects[0].position.x() += 0.015;
  EXPECT_TRUE(backOffFromClutter(*model, o, x, 0, {back, turned, pushed}, failed)) << "on: none repeats";
}

// feasibility.clear_needs_open_side, both positions: the 3 cm box 4.5 cm
// before the 4 cm target, the gripper arriving at 90 degrees. On the way in
// from any side turned by less than 75 degrees the box is in line before
// the target; turned by 80 it is not. Offered only +-30, no side is clear:
// on goes through, off backs off. Offered +-80 too, both back off.
TEST(BackOffFromClutter, OnlyTowardASideThatIsClearWhenAsked) {
  const auto model = WorldModel::build(test::boxBeforeTheTarget(), test::worldOptions());
  const WorldState x = model->initialState();
  PlannerOptions o;
  o.feasibility.clear_before_target = true;
  o.approach.avoid_failed = 20 * kDeg;
  o.approach.clear_along_approach = true;
  const FailedApproaches failed(o.approach.avoid_failed);
  for (bool needs : {false, true}) {
    o.feasibility.clear_needs_open_side = needs;
    o.approach.angles = {-30 * kDeg, 30 * kDeg};
    EXPECT_EQ(backOffFromClutter(*model, o, x, 0, {}, failed), !needs) << needs << ": only +-30 on offer";
    o.approach.angles = {-30 * kDeg, 30 * kDeg, -80 * kDeg, 80 * kDeg};
    EXPECT_TRUE(backOffFromClutter(*model, o, x, 0, {}, failed)) << needs << ": +-80 on offer";
  }
  // Only the sides a plan afresh would offer count: with the +-80 sides
  // failed before, nothing clear is left.
  o.feasibility.clear_needs_open_side = true;
  FailedApproaches failed80(o.approach.avoid_failed);
  failed80.remember(10 * kDeg);
  failed80.remember(170 * kDeg);
  EXPECT_FALSE(backOffFromClutter(*model, o, x, 0, {}, failed80));
}

}  // namespace
}  // namespace gic

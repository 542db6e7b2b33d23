#include <gtest/gtest.h>

#include <cmath>

#include "grasp_in_clutter/core/planning/fresh_start.h"
#include "grasp_in_clutter/core/planning/straight_line.h"
#include "grasp_in_clutter/core/scene/scene_file.h"
#include "test_helpers.h"

namespace gic
{
namespace
{

constexpr double kDeg = M_PI / 180.0;

// two_objects: the gripper 40 cm before the target, facing it (+y), so the
// straight line arrives at 90 degrees and each approach path at 90 + angle.
struct Fixture
{
  Fixture()
    : model(WorldModel::build(loadSceneFile(std::string(GIC_SOURCE_DIR) + "/models/scenes/two_objects.yaml"),
                              test::worldOptions())),
      x(model->initialState())
  {
    o.approach.angles = {-30 * kDeg, 30 * kDeg, -60 * kDeg, 60 * kDeg};
    o.approach.avoid_failed = 20 * kDeg;
  }
  std::shared_ptr<const WorldModel> model;
  WorldState x;
  PlannerOptions o;
};

// The heading a sequence arrives at, if nothing is in the way.
double arrival(const WorldState& x, const std::vector<Control>& controls, double dt)
{
  double heading = x.robot[kRobotRotation];
  for (const Control& u : controls) heading += u[kRobotRotation] * dt;
  return std::remainder(heading, 2.0 * M_PI);
}

TEST(FailedApproaches, ASideIsBlockedWithinTheWindowAcrossPlusMinusPi)
{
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
TEST(FreshStart, LeavesOutTheSideThatFailedOnlyWhenAsked)
{
  Fixture f;
  const double dt = f.o.pbsto.control_duration;
  for (double window : {0.0, 20 * kDeg})
  {
    FailedApproaches failed(window);
    failed.remember(M_PI / 2);
    const FreshStart start = freshStart(*f.model, f.x, 0, f.o, false, failed);
    if (window == 0.0)
    {
      EXPECT_NEAR(arrival(f.x, start.first, dt), M_PI / 2, 1e-9);
      EXPECT_EQ(start.first, initialLine(*f.model, f.x, 0, f.o));
      EXPECT_EQ(start.others.size(), 4u);
      continue;
    }
    EXPECT_NEAR(arrival(f.x, start.first, dt), 60 * kDeg, 1e-9);
    ASSERT_EQ(start.others.size(), 3u);
    for (const auto& others : start.others) EXPECT_GT(std::abs(arrival(f.x, others, dt) - M_PI / 2), 20 * kDeg);
    EXPECT_FALSE(failed.exhausted());
  }
}

// Every side on offer has failed: all are offered again, the memory is
// cleared and the run is told to go through the clutter (exhausted), after
// which nothing more is remembered.
TEST(FreshStart, EverySideFailedOffersAllAndTheRunGoesThrough)
{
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
TEST(FreshStart, APushLeavesOutTheStraightLine)
{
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

// backOffFromClutter: a 3 cm box between the fingers before the target.
// The run backs off while a side is left to try, whatever sides failed
// before; once every side has failed it goes through; and never with the
// lever off or nothing in line.
TEST(BackOffFromClutter, WhileASideIsLeftAndOnlyWithTheLeverOn)
{
  const auto model = WorldModel::build(test::boxBeforeTheTarget(), test::worldOptions());
  WorldState x = model->initialState();
  ASSERT_TRUE(model->clutterBeforeObject(x, 0));
  PlannerOptions o = test::shippedOptions();
  FailedApproaches failed(20 * kDeg);
  EXPECT_TRUE(backOffFromClutter(*model, o, x, 0, failed)) << "nothing failed yet";
  failed.remember(95 * kDeg);
  EXPECT_TRUE(backOffFromClutter(*model, o, x, 0, failed)) << "this side failed before";
  failed.exhaust();
  EXPECT_FALSE(backOffFromClutter(*model, o, x, 0, failed)) << "every side failed";
  o.feasibility.clear_before_target = false;
  EXPECT_FALSE(backOffFromClutter(*model, o, x, 0, FailedApproaches(0.0))) << "the lever off";
  o.feasibility.clear_before_target = true;
  x.objects[1].position.x() = 0.1;  // the box out of line
  EXPECT_FALSE(backOffFromClutter(*model, o, x, 0, FailedApproaches(0.0))) << "nothing in line";
}

}  // namespace
}  // namespace gic

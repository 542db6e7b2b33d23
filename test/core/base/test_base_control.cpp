#include <gtest/gtest.h>

#include <cmath>

#include "grasp_in_clutter/core/base/base_transform.h"
#include "grasp_in_clutter/core/base/velocity_limiter.h"

namespace gic
{
namespace
{

const GripperInBase kMount{0.8, 0.1, 0.0};

TEST(BaseTransform, PureTranslationPassesThroughRotated)
{
  // Base facing +y (theta = pi/2): a gripper velocity +y in the table is +x in the base.
  const BaseTwist t = gripperToBaseTwist(Eigen::Vector3d(0.0, 0.04, 0.0), M_PI / 2, kMount);
  EXPECT_NEAR(t.vx, 0.04, 1e-12);
  EXPECT_NEAR(t.vy, 0.0, 1e-12);
  EXPECT_NEAR(t.wz, 0.0, 1e-12);
}

TEST(BaseTransform, TurningTheGripperInPlaceSwingsTheBase)
{
  // The gripper turns on the spot: the base must move on a circle around it,
  // v_base = -w x r. Base at theta = 0, r = (0.8, 0.1): v_base = -w (-0.1, 0.8).
  const double w = 0.2;
  const BaseTwist t = gripperToBaseTwist(Eigen::Vector3d(0, 0, w), 0.0, kMount);
  EXPECT_NEAR(t.vx, w * 0.1, 1e-12);
  EXPECT_NEAR(t.vy, -w * 0.8, 1e-12);
  EXPECT_NEAR(t.wz, w, 1e-12);
}

TEST(BaseTransform, InverseGivesTheGripperVelocityBack)
{
  for (double theta : {0.0, 0.7, -2.0, 3.0})
  {
    const Eigen::Vector3d v(0.03, -0.02, 0.15);
    const Eigen::Vector3d back = baseTwistToGripper(gripperToBaseTwist(v, theta, kMount), theta, kMount);
    EXPECT_TRUE(back.isApprox(v, 1e-12)) << theta;
  }
}

TEST(BaseTransform, PosesRoundTrip)
{
  const GripperInBase mount{0.8, 0.1, 0.3};
  const PlanarPose2 base{1.0, -2.0, 0.5};
  const PlanarPose2 gripper = gripperFromBase(base, mount);
  EXPECT_NEAR(gripper.theta, 0.8, 1e-12);
  const PlanarPose2 again = baseFromGripper(gripper, mount);
  EXPECT_NEAR(again.x, base.x, 1e-12);
  EXPECT_NEAR(again.y, base.y, 1e-12);
  EXPECT_NEAR(again.theta, base.theta, 1e-12);
  // Moving the base by its twist for a short time moves the gripper by the mapped velocity.
  const BaseTwist t{0.1, 0.05, 0.2};
  const double dt = 1e-6;
  const double c = std::cos(base.theta), s = std::sin(base.theta);
  const PlanarPose2 moved{base.x + (c * t.vx - s * t.vy) * dt, base.y + (s * t.vx + c * t.vy) * dt,
                          base.theta + t.wz * dt};
  const PlanarPose2 g2 = gripperFromBase(moved, mount);
  const Eigen::Vector3d v = baseTwistToGripper(t, base.theta, mount);
  EXPECT_NEAR((g2.x - gripper.x) / dt, v.x(), 1e-5);
  EXPECT_NEAR((g2.y - gripper.y) / dt, v.y(), 1e-5);
}

// A limit that bites scales the whole twist: its direction, and so the
// gripper's velocity through the mount, keeps its direction.
TEST(VelocityLimiter, ClampsSpeedKeepingDirection)
{
  const VelocityLimits limits;
  const BaseTwist out = limitTwist({3.0, 4.0, 5.0}, {3.0, 4.0, 5.0}, 0.0, limits);
  EXPECT_NEAR(std::hypot(out.vx, out.vy), 1.1, 1e-12);
  EXPECT_NEAR(out.vx / out.vy, 0.75, 1e-12);
  EXPECT_NEAR(out.wz, 5.0 * 1.1 / 5.0, 1e-12);  // scaled with the speed, within its own limit
}

TEST(VelocityLimiter, ATurnRateOverItsLimitSlowsTheWholeTwist)
{
  const VelocityLimits limits;
  const BaseTwist command{0.3, -0.1, 4.0};
  const BaseTwist out = limitTwist(command, command, 0.0, limits);
  EXPECT_NEAR(out.wz, 2.0, 1e-12);
  EXPECT_NEAR(out.vx, 0.15, 1e-12);
  EXPECT_NEAR(out.vy, -0.05, 1e-12);
  // So the gripper moves the way the command would, at half the speed.
  const Eigen::Vector3d wanted = baseTwistToGripper(command, 0.3, kMount);
  const Eigen::Vector3d got = baseTwistToGripper(out, 0.3, kMount);
  EXPECT_NEAR(got.normalized().dot(wanted.normalized()), 1.0, 1e-12);
  EXPECT_NEAR(got.norm(), 0.5 * wanted.norm(), 1e-12);
}

TEST(VelocityLimiter, ClampsAcceleration)
{
  const VelocityLimits limits;
  const BaseTwist out = limitTwist({1.0, 0.0, 0.04}, {0.0, 0.0, 0.0}, 0.02, limits);
  EXPECT_NEAR(out.vx, 2.5 * 0.02, 1e-12);
  EXPECT_NEAR(out.wz, 0.04 * 2.5 * 0.02, 1e-12);  // the turn rate grows with the speed, as commanded
  // The angular limit scales the linear change too.
  const BaseTwist turn = limitTwist({0.01, 0.0, 1.0}, {0.0, 0.0, 0.0}, 0.02, limits);
  EXPECT_NEAR(turn.wz, 1.0 * 0.02, 1e-12);
  EXPECT_NEAR(turn.vx, 0.01 * 0.02, 1e-12);
  // A sign flip is limited the same way.
  const BaseTwist flip = limitTwist({-1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 0.02, limits);
  EXPECT_NEAR(flip.vx, 1.0 - 0.05, 1e-12);
}

// The gripper velocity the base makes: a turn in place swings the base at
// 0.8 m/s per rad/s, so 1 rad/s asks 0.81 m/s of a base capped at 0.5 and
// the gripper gets the turn scaled by 0.5 / 0.81, not a shifted path.
TEST(VelocityLimiter, TheGripperGetsTheLimitedTwistThroughTheMount)
{
  VelocityLimits limits;
  limits.max_linear = 0.5;
  BaseTwist twist;
  const Eigen::Vector3d turn(0.0, 0.0, 1.0);
  const Eigen::Vector3d got = limitGripperVelocity(turn, 0.4, kMount, limits, twist, 0.0);
  const double s = 0.5 / std::hypot(0.8, 0.1);
  EXPECT_TRUE(got.isApprox(s * turn, 1e-12)) << got.transpose();
  EXPECT_NEAR(std::hypot(twist.vx, twist.vy), 0.5, 1e-12);
  // With dt the change from `twist` is limited too, and `twist` moves on.
  const Eigen::Vector3d back = limitGripperVelocity(-turn, 0.4, kMount, limits, twist, 0.02);
  EXPECT_NEAR(back.z(), s - 1.0 * 0.02, 1e-12);
  EXPECT_NEAR(twist.wz, back.z(), 1e-12);
}

}  // namespace
}  // namespace gic

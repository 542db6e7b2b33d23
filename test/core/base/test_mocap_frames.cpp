#include <gtest/gtest.h>

#include <cmath>

#include "grasp_in_clutter/core/base/mocap_frames.h"

namespace gic
{
namespace
{

Eigen::Quaterniond yaw(double a) { return Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ())); }

// A pivot 3 cm above the centre and 2 cm along the object's x: with the object
// turned a quarter turn, the pivot's x offset shows up along the table's y.
TEST(MocapFrames, APivotOffsetIsTakenInTheObjectsOwnFrame)
{
  const Eigen::Vector3d pivot_in_object(0.02, 0.0, 0.03);
  RigidPose pivot;
  pivot.position = Eigen::Vector3d(0.5, 0.2, 0.09);
  pivot.orientation = yaw(M_PI / 2);
  const RigidPose centre = centreFromPivot(pivot, pivot_in_object);
  EXPECT_NEAR(centre.position.x(), 0.5, 1e-12);
  EXPECT_NEAR(centre.position.y(), 0.18, 1e-12);
  EXPECT_NEAR(centre.position.z(), 0.06, 1e-12);
  EXPECT_TRUE(centre.orientation.isApprox(pivot.orientation));
  const RigidPose back = pivotFromCentre(centre, pivot_in_object);
  EXPECT_TRUE(back.position.isApprox(pivot.position, 1e-12));
}

// What the emulator publishes (the pivot, in a world where the table stands
// turned and raised) and what the estimator recovers (through the table's
// pose, then the pivot): the object's centre in the table frame.
TEST(MocapFrames, AWorldPoseOfAPivotComesBackAsTheCentreInTheTableFrame)
{
  RigidPose table_in_world;
  table_in_world.position = Eigen::Vector3d(2.0, -1.0, 0.74);
  table_in_world.orientation = yaw(0.5);
  RigidPose centre;
  centre.position = Eigen::Vector3d(0.12, -0.05, 0.03);
  centre.orientation = yaw(-1.2);
  const Eigen::Vector3d pivot_in_object(0.0, 0.0, 0.03);  // on the top face of a 6 cm object
  const RigidPose published = table_in_world * pivotFromCentre(centre, pivot_in_object);
  EXPECT_NEAR(published.position.z(), 0.74 + 0.06, 1e-12) << "the top face, in the world";
  const RigidPose recovered = centreFromPivot(inverse(table_in_world) * published, pivot_in_object);
  EXPECT_TRUE(recovered.position.isApprox(centre.position, 1e-12));
  EXPECT_TRUE(recovered.orientation.isApprox(centre.orientation, 1e-12));
}

TEST(MocapFrames, ABodysOwnPivotComesBeforeTheRule)
{
  PivotOffsets pivots;
  pivots.per_body["cup"] = Eigen::Vector3d(0.01, 0.0, 0.02);
  EXPECT_TRUE(pivots.of("cup", 0.12).isApprox(Eigen::Vector3d(0.01, 0.0, 0.02)));
  EXPECT_TRUE(pivots.of("box", 0.12).isZero()) << "the centre";
  pivots.on_top = true;
  EXPECT_TRUE(pivots.of("box", 0.12).isApprox(Eigen::Vector3d(0.0, 0.0, 0.06))) << "the top face's centre";
  EXPECT_TRUE(pivots.of("cup", 0.12).isApprox(Eigen::Vector3d(0.01, 0.0, 0.02)));
}

TEST(MocapFrames, AnUprightObjectAtHalfItsHeightPasses)
{
  RigidPose centre;
  centre.position = Eigen::Vector3d(0.1, -0.2, 0.06);
  centre.orientation = yaw(1.0);
  EXPECT_EQ(tiltProblem("cup", centre), "");
  EXPECT_EQ(heightProblem("cup", centre, 0.12), "");
  centre.position.z() = 0.069;  // within 1 cm
  EXPECT_EQ(heightProblem("cup", centre, 0.12), "");
  centre.orientation = centre.orientation * Eigen::AngleAxisd(0.15, Eigen::Vector3d::UnitX());  // 8.6 deg
  EXPECT_EQ(tiltProblem("cup", centre), "");
}

// What a Z-up Motive stream through mocap_optitrack's Y-up swap looks like:
// the object turned a quarter turn about x.
TEST(MocapFrames, AnObjectOnItsSideIsNamedWithTheAxisConvention)
{
  RigidPose centre;
  centre.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  centre.position = Eigen::Vector3d(0.1, -0.06, 0.0);
  const std::string problem = tiltProblem("object_3", centre);
  EXPECT_NE(problem.find("'object_3'"), std::string::npos) << problem;
  EXPECT_NE(problem.find("90 deg"), std::string::npos) << problem;
  EXPECT_NE(problem.find("up axis"), std::string::npos) << problem;
  centre.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()));  // upside down
  EXPECT_NE(tiltProblem("object_3", centre).find("180 deg"), std::string::npos);
}

TEST(MocapFrames, AnUprightObjectAtTheWrongHeightPointsAtThePivotAndTable)
{
  RigidPose centre;
  centre.position = Eigen::Vector3d(0.0, 0.0, 0.075);  // 1.5 cm too high
  EXPECT_EQ(tiltProblem("box_2", centre), "");
  const std::string problem = heightProblem("box_2", centre, 0.12);
  EXPECT_NE(problem.find("'box_2'"), std::string::npos) << problem;
  EXPECT_NE(problem.find("pivots"), std::string::npos) << problem;
  EXPECT_NE(problem.find("table_in_mocap"), std::string::npos) << problem;
}

// base_link 0.3 m ahead of the rigid body's pivot, turned with it: the pivot
// at the origin facing +y puts base_link at (0, 0.3).
TEST(MocapFrames, BaseLinkFollowsTheBodyThroughItsOffset)
{
  const PlanarPose2 offset{0.3, 0.0, 0.1};
  const PlanarPose2 base_link = baseLinkFromBody({0.0, 0.0, M_PI / 2}, offset);
  EXPECT_NEAR(base_link.x, 0.0, 1e-12);
  EXPECT_NEAR(base_link.y, 0.3, 1e-12);
  EXPECT_NEAR(base_link.theta, M_PI / 2 + 0.1, 1e-12);
  const PlanarPose2 body = bodyFromBaseLink(base_link, offset);
  EXPECT_NEAR(body.x, 0.0, 1e-12);
  EXPECT_NEAR(body.y, 0.0, 1e-12);
  EXPECT_NEAR(body.theta, M_PI / 2, 1e-12);
}

}  // namespace
}  // namespace gic

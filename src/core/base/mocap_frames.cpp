#include "grasp_in_clutter/core/base/mocap_frames.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gic
{

RigidPose operator*(const RigidPose& a, const RigidPose& b)
{
  return {a.position + a.orientation * b.position, a.orientation * b.orientation};
}

RigidPose inverse(const RigidPose& pose)
{
  const Eigen::Quaterniond q = pose.orientation.conjugate();
  return {-(q * pose.position), q};
}

RigidPose centreFromPivot(const RigidPose& pivot, const Eigen::Vector3d& pivot_in_object)
{
  RigidPose centre = pivot;
  centre.position = pivot.position - pivot.orientation * pivot_in_object;
  return centre;
}

RigidPose pivotFromCentre(const RigidPose& centre, const Eigen::Vector3d& pivot_in_object)
{
  RigidPose pivot = centre;
  pivot.position = centre.position + centre.orientation * pivot_in_object;
  return pivot;
}

Eigen::Vector3d PivotOffsets::of(const std::string& body, double height) const
{
  const auto it = per_body.find(body);
  if (it != per_body.end()) return it->second;
  return on_top ? Eigen::Vector3d(0.0, 0.0, height / 2) : Eigen::Vector3d::Zero();
}

std::string tiltProblem(const std::string& body, const RigidPose& centre_in_table, const UprightTolerance& tolerance)
{
  const Eigen::Vector3d up = centre_in_table.orientation.normalized() * Eigen::Vector3d::UnitZ();
  const double tilt = std::acos(std::clamp(up.z(), -1.0, 1.0));
  if (tilt <= tolerance.max_tilt) return "";
  char text[160];
  std::snprintf(text, sizeof text, "rigid body '%s' is not upright: its z axis is %.0f deg from the table's (at most %.0f). ",
                body.c_str(), tilt * 180 / M_PI, tolerance.max_tilt * 180 / M_PI);
  return text + std::string("Check the axis convention: mocap_optitrack swaps y and z for a Y-up stream, so Motive's "
                            "up axis must be Y (vrpn_client_ros takes the stream as it is: Z-up); and create the rigid "
                            "body with the object standing squared to the table's axes");
}

std::string heightProblem(const std::string& body, const RigidPose& centre_in_table, double height,
                          const UprightTolerance& tolerance)
{
  const double z = centre_in_table.position.z();
  if (std::abs(z - height / 2) <= tolerance.height) return "";
  char text[300];
  std::snprintf(text, sizeof text,
                "rigid body '%s' has its centre %.3f m above the table top, not h/2 = %.3f m (within %.3f): check "
                "the table's pose in the mocap frame (table_body or table_in_mocap), this body's pivot (pivots) and "
                "its height in the scene",
                body.c_str(), z, height / 2, tolerance.height);
  return text;
}

// The same planar composition as the gripper's mount on the base.
PlanarPose2 baseLinkFromBody(const PlanarPose2& body, const PlanarPose2& base_link_in_body)
{
  return gripperFromBase(body, {base_link_in_body.x, base_link_in_body.y, base_link_in_body.theta});
}

PlanarPose2 bodyFromBaseLink(const PlanarPose2& base_link, const PlanarPose2& base_link_in_body)
{
  return baseFromGripper(base_link, {base_link_in_body.x, base_link_in_body.y, base_link_in_body.theta});
}

}  // namespace gic

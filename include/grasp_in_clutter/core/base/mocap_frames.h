// From a rigid body's mocap pose to the object's pose in the table frame
// (issue 28). A rigid body's pivot sits where Motive put it (by default the
// centroid of its markers), not at the object's centre, so each body has a
// pivot offset; and a wrong axis convention (mocap_optitrack swaps y and z,
// assuming Motive streams Y-up) gives objects that lie on their side or
// float, which the upright check names at start-up. ROS-free: the state
// estimator transforms the poses into the table frame with tf2 first.
#pragma once

#include <Eigen/Geometry>

#include <map>
#include <string>

#include "grasp_in_clutter/core/base/base_transform.h"

namespace gic
{

struct RigidPose
{
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

// Poses as transforms: a * b is b (in a's frame) in a's parent frame.
RigidPose operator*(const RigidPose& a, const RigidPose& b);
RigidPose inverse(const RigidPose& pose);

// pivot_in_object: where the rigid body's pivot sits in the object's own
// frame, measured from the object's centre (config/mocap.yaml, pivots). The
// rigid body's axes are the object's (create it in Motive with the object
// squared to the table's axes).
RigidPose centreFromPivot(const RigidPose& pivot, const Eigen::Vector3d& pivot_in_object);
RigidPose pivotFromCentre(const RigidPose& centre, const Eigen::Vector3d& pivot_in_object);

// Where each rigid body's pivot sits in its object (config/mocap.yaml): the
// body's own entry, else the centre of the object's top face (markers stuck
// on top, Motive's pivot at their centroid) or the object's centre.
struct PivotOffsets
{
  bool on_top = false;
  std::map<std::string, Eigen::Vector3d> per_body;

  Eigen::Vector3d of(const std::string& body, double height) const;
};

struct UprightTolerance
{
  double max_tilt = 0.175;  // rad (10 deg) between the object's z axis and the table's
  double height = 0.01;     // m the centre may be from h / 2 above the table top
};

// Empty if the object stands upright (its z axis within max_tilt of the
// table's); else a sentence that names the body and suggests the axis
// convention. The state estimator refuses to plan with such an object.
std::string tiltProblem(const std::string& body, const RigidPose& centre_in_table,
                        const UprightTolerance& tolerance = {});
// Empty if the object, `height` tall in the scene, has its centre at h / 2
// above the table top (within tolerance.height); else a sentence that names
// the body and points at the table's pose and the pivot. Reported, not
// refused: a planning scene with uncertain sizes is off by more than that.
std::string heightProblem(const std::string& body, const RigidPose& centre_in_table, double height,
                          const UprightTolerance& tolerance = {});

// The base's mocap body to the Ridgeback's base_link, whose body twist its
// controller takes: base_link_in_body is base_link's planar pose in the rigid
// body's frame (config/robot.yaml).
PlanarPose2 baseLinkFromBody(const PlanarPose2& body, const PlanarPose2& base_link_in_body);
PlanarPose2 bodyFromBaseLink(const PlanarPose2& base_link, const PlanarPose2& base_link_in_body);

}  // namespace gic

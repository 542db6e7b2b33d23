#include "grasp_in_clutter/core/physics/mjcf.h"

#include <cmath>
#include <sstream>

#include "grasp_in_clutter/core/common/number_format.h"

namespace gic
{

namespace
{

std::string num(double v)
{
  return formatExact(v);
}

}  // namespace

ContactBuffers contactBuffers(const Scene& scene, const PhysicsOptions& physics)
{
  ContactBuffers b;
  b.contacts = physics.contacts_per_object * static_cast<int>(scene.objects.size()) + kRobotContacts;
  b.rows = 4 * b.contacts + kRobotRows;
  return b;
}

std::string sceneToMjcf(const Scene& scene, const PhysicsOptions& physics, const std::string& robot_mjcf_path)
{
  const ContactBuffers buffers = contactBuffers(scene, physics);
  std::ostringstream x;
  x << "<mujoco model=\"grasp_in_clutter_scene\">\n"
    << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
    << "  <option timestep=\"" << num(physics.timestep) << "\" iterations=\"" << physics.solver_iterations
    << "\" tolerance=\"" << num(physics.solver_tolerance) << "\" integrator=\"Euler\" cone=\"pyramidal\">\n"
    << "    <flag multiccd=\"" << (physics.multiccd ? "enable" : "disable") << "\"/>\n"
    << "  </option>\n"
    << "  <size nconmax=\"" << buffers.contacts << "\" njmax=\"" << buffers.rows << "\"/>\n"
    << "  <default><geom solref=\"" << num(physics.contact_timeconst) << " 1\"/></default>\n"
    << "  <include file=\"" << robot_mjcf_path << "\"/>\n"
    << "  <worldbody>\n";
  const double hx = 0.5 * scene.table.size_x, hy = 0.5 * scene.table.size_y;
  // The table top is a plane: MuJoCo 2.2's box-box collider makes phantom deep
  // contacts between a small box and a large one (mujoco issue 3476), which
  // throws resting objects off. A plane is infinite, so nothing falls over
  // the edge in the simulation; an object counts as dropped as soon as its
  // centre of mass leaves the table's rectangle (WorldModel::objectOffTable),
  // the moment a real one would tip over the edge.
  x << "    <geom name=\"table\" type=\"plane\" size=\"" << num(hx) << " " << num(hy) << " 0.01\" friction=\""
    << num(physics.table_friction) << " 0.005 0.0001\" contype=\"" << kContactTable
    << "\" conaffinity=\"0\" rgba=\"0.8 0.7 0.55 1\"/>\n";
  for (const ObjectSpec& o : scene.objects)
  {
    x << "    <body name=\"" << o.name << "\" pos=\"" << num(o.pose.x) << " " << num(o.pose.y) << " "
      << num(0.5 * o.height) << "\" euler=\"0 0 " << num(o.pose.yaw) << "\">\n"
      << "      <freejoint name=\"" << o.name << "\"/>\n"
      << "      <geom name=\"" << o.name << "\" ";
    if (o.shape == Shape::kBox)
      x << "type=\"box\" size=\"" << num(0.5 * o.extent_x) << " " << num(0.5 * o.extent_y) << " " << num(0.5 * o.height)
        << "\"";
    else
      x << "type=\"cylinder\" size=\"" << num(o.radius) << " " << num(0.5 * o.height) << "\"";
    x << " mass=\"" << num(o.mass) << "\" friction=\"" << num(o.friction)
      << " 0.005 0.0001\" priority=\"1\" condim=\"3\" contype=\"" << kContactObject << "\" conaffinity=\""
      << (kContactObject | kContactTable | kContactRobot) << "\""
      << (o.name == "target" ? " rgba=\"0.9 0.2 0.2 1\"" : " rgba=\"0.2 0.5 0.9 1\"") << "/>\n    </body>\n";
  }
  x << "  </worldbody>\n</mujoco>\n";
  return x.str();
}

}  // namespace gic

#include "grasp_in_clutter/core/planning/closing_turns.h"

#include <cmath>

namespace gic {

std::vector<Control> turnAboutObject(const WorldModel& model, const WorldState& state, int object, double angle,
                                     int steps, double duration) {
  const Eigen::Vector2d centre = state.objects[object].position.head<2>();
  const double reach = model.gripper().grasp_point;
  const double theta0 = state.robot[kRobotRotation];
  Eigen::Vector2d palm(state.robot[kRobotX], state.robot[kRobotY]);
  std::vector<Control> controls;
  for (int i = 1; i <= steps; ++i) {
    // The palm pose with the grasp point on the centre, a fraction i/steps of the way round.
    const double theta = theta0 + angle * i / steps;
    const Eigen::Vector2d next = centre - reach * Eigen::Vector2d(std::cos(theta), std::sin(theta));
    Control u = Control::Zero();
    u.head<2>() = (next - palm) / duration;
    u[kRobotRotation] = angle / steps / duration;
    controls.push_back(u);
    palm = next;
  }
  return controls;
}

}  // namespace gic

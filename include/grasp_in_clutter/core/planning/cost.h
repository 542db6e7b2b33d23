// The cost of Eq. (2) (paper, "Physics-based trajectory optimization"):
//   w_g c_g(x_n) + sum_t (w_a c_a + w_d c_d + w_e c_e).
#pragma once

#include "grasp_in_clutter/core/physics/world_model.h"
#include "grasp_in_clutter/core/physics/world_state.h"
#include "grasp_in_clutter/core/planning/clutter_field.h"
#include "grasp_in_clutter/core/planning/planner_options.h"

namespace gic
{

class CostModel
{
public:
  CostModel(const WorldModel& model, const CostWeights& weights, int target);

  // c_g = d_T^2 + w_phi phi_T^2. d_T: from the gripper's fixed point (the
  // grasp_point site, halfway along the fingers) to the target's centre.
  // phi_T: between the gripper's forward axis and the line from the palm
  // centre to the target (ours: measured from the palm so that it stays
  // defined as d_T goes to zero).
  double goalDistance(const WorldState& x) const;
  double goalAngle(const WorldState& x) const;
  double goal(const WorldState& x) const;

  // c_d: sum over the objects other than the target of the squared
  // displacement of their centres between x_t and x_{t+1} [m^2].
  double disturbance(const WorldState& x_t, const WorldState& x_next) const;

  // c_e: for every object (the target too) outside the safe zone at t+1,
  // exp(k d_E) - 1 with d_E its push between t and t+1 [m]. Ours: the paper's
  // exp(k d_E) minus one, so that an object resting near the edge costs
  // nothing; only pushing it there does.
  double edge(const WorldState& x_t, const WorldState& x_next) const;

  // c_a = |u_t - u_{t-1}|^2 (u_{-1} = 0).
  static double acceleration(const Control& u_previous, const Control& u);

  // The weighted running term of step t, and the weighted terminal term.
  double step(const Control& u_previous, const Control& u, const WorldState& x_t, const WorldState& x_next) const;
  double terminal(const WorldState& x_final) const { return weights_.w_g * goal(x_final); }
  // What PBSTO minimises at the end of a rollout: terminal(x_n) plus two
  // terms of ours (both 0 in the paper's cost, and not part of the
  // execution cost a study reports):
  //   w_clear * how far other objects reach between the fingers at x_n
  //     (WorldModel::clutterBetweenFingers): closing should squeeze only the target;
  //   w_g ((d_T + detour)^2 - d_T^2): c_g's distance lengthened by the way
  //     round the clutter of the rollout's start (ClutterField, w_detour), 0 in the open.
  double planningTerminal(const WorldState& x_final) const;
  // The clutter of x_0 that planningTerminal's detour sees (none when
  // w_detour is 0); PBSTO calls it once per call, before its rollouts.
  void observeClutter(const WorldState& x_0);
  // Inside the table shrunk by safe_zone_margin on every side.
  bool inSafeZone(const Eigen::Vector3d& position) const;
  // How far a position is inside the table's nearest edge [m] (< 0: beyond it).
  double edgeDistance(const Eigen::Vector3d& position) const;
  const CostWeights& weights() const { return weights_; }
  int target() const { return target_; }
  // Another goal on the same planning world (Pbsto::setTarget).
  void setTarget(int target) { target_ = target; }
  // The same scene with other object sizes (Pbsto::setModel).
  void setModel(const WorldModel& model) { model_ = &model; }

private:
  Eigen::Vector2d graspPoint(const WorldState& x) const;  // the grasp_point site, in the table's plane

  const WorldModel* model_;  // Pbsto::setModel may change it
  CostWeights weights_;
  int target_;
  double half_x_, half_y_;
  ClutterField field_;
};

}  // namespace gic

// Ours: how much longer the way to the target is through the clutter than
// in the open, for the grasp point of the gripper. PBSTO's rollouts are a
// few actions long and c_g (Eq. 2) measures the straight distance, so in
// front of a wall of objects every short plan looks as good as another and
// the re-plans wander (docs/notebook/or_optimiser.md). The field is the
// cost-to-go that c_g leaves out: a grid over the table, each cell's cost
// per metre 1 plus `crossing` (cost.w_detour) for each object other than
// the target whose footprint, grown by kClearance, covers it; Dijkstra from
// the target. The detour at a point is that distance less the same grid's
// distance without objects, so it is 0 in the open and c_g is the paper's there.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "grasp_in_clutter/core/physics/world_model.h"
#include "grasp_in_clutter/core/physics/world_state.h"

namespace gic
{

class ClutterField
{
public:
  static constexpr double kCell = 0.02;       // grid spacing [m]
  static constexpr double kClearance = 0.03;  // footprints grown by this [m]: the fingers' reach past the grasp point
  static constexpr double kBeyondTable = 0.05;  // the grid reaches this far past the table's edges [m]

  // The field of `target` among the objects of x, in model's table; a metre
  // through an object's grown footprint costs 1 + `crossing`.
  void build(const WorldModel& model, const WorldState& x, int target, double crossing);
  bool built() const { return n_ > 0; }
  // The detour [m, >= 0] from p (the table's frame) to the target, bilinear
  // between cells; beyond the grid, its border's value; 0 before build.
  double detour(const Eigen::Vector2d& p) const;

private:
  int index(int i, int j) const { return j * n_ + i; }
  int n_ = 0;            // cells a side
  double origin_ = 0.0;  // the first cell's centre, both axes [m]
  std::vector<double> detour_;
};

}  // namespace gic

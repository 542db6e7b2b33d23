// Ours (pbsto.freeze_margin): a rollout simulates only the objects that can
// take part in it. An object farther from every moving body than the margin
// is frozen: its contacts are switched off and its weight is held by an
// applied force, so it keeps its resting pose at no cost to the constraint
// solver, whose work grows with the contacts (docs/benchmarks.md). After
// every physics step a frozen object that a moving body (the gripper, or an
// awake object that has moved) comes within the margin of wakes up: its
// contacts come back before any body can reach it. And an awake object that
// has come to rest again, upright on the table, touching nothing else, with
// no moving body within twice the margin, freezes again where it rests: it
// is then what the rollout's start would have frozen. So a frozen object
// behaves as a resting one does in the full model, and the rollout's
// prediction of what moves is the full model's (test_frozen_objects.cpp).
//
// It owns a copy of the mjModel (the contact switches are model fields), so
// each World that freezes steps its own copy; the planning worlds only,
// never the execution world.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "grasp_in_clutter/core/physics/world_model.h"

namespace gic
{

class FrozenObjects
{
public:
  // margin [m]: between the bodies' planar extents. At least the farthest a
  // body can move in one physics step (physics.max_object_speed x timestep),
  // else a contact could be missed: throws std::invalid_argument naming
  // pbsto.freeze_margin.
  FrozenObjects(const WorldModel& world, double margin);
  ~FrozenObjects();
  FrozenObjects(const FrozenObjects&) = delete;
  FrozenObjects& operator=(const FrozenObjects&) = delete;

  // The model the World steps: the shared one but for the frozen contacts.
  mjModel* model() { return model_; }

  // The calls below need d's positions current (after mj_forward or mj_step).
  // At a rollout's start: freezes every object farther than the margin from
  // the gripper.
  void freezeOutOfReach(mjData* d);
  // After a physics step: wakes what a moving body came near, and freezes
  // again what has come to rest away from every moving body.
  void afterStep(mjData* d);
  // As recorded by frozen() (a snapshot): empty or all zero is all awake.
  // Applied to every object, whatever `d` held before (a data MuJoCo reset).
  // Waking moves an object to its resting height: set the poses after it,
  // then startRollout (which objects have moved is measured from there).
  void setFrozen(const std::vector<char>& frozen, mjData* d);
  void startRollout(const mjData* d);
  const std::vector<char>& frozen() const { return frozen_; }
  int frozenCount() const { return frozen_count_; }

private:
  void freeze(int object, mjData* d);
  void wake(int object, mjData* d);
  void findMovers(const mjData* d);
  // Some geom of the object is within `margin` of a mover other than itself.
  bool nearMover(int object, const mjData* d, double margin) const;
  void wakeNear(mjData* d);
  void freezeResting(mjData* d);
  // The farthest any point of the geom is from its centre in the table's plane.
  double planarExtent(const mjData* d, int geom) const;
  void measureRestingHeights();

  const WorldModel& world_;
  mjModel* model_ = nullptr;
  double margin_;
  std::vector<int> robot_geoms_;
  std::vector<char> frozen_;  // per object
  std::vector<double> resting_height_;  // per object: its centre's z standing upright at rest
  int frozen_count_ = 0;
  std::vector<double> start_pose_;  // per object: its qpos (position, quaternion) where the rollout started
  std::vector<int> geom_object_;  // per geom: the object it belongs to, or -1
  std::vector<int> rest_steps_;   // per object: physics steps at rest in a row
  std::vector<char> touches_;     // scratch: per object, in contact with other than the table
  struct Mover
  {
    double x, y, extent;
    int object;  // -1: the robot
  };
  std::vector<Mover> movers_;  // scratch of afterStep
};

}  // namespace gic

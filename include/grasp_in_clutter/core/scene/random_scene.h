// Random scenes as in the paper ("Simulation experiments" and its first
// footnote). Seeded with gic::Rng, so a seed gives the same scene everywhere.
#pragma once

#include <cstdint>

#include "grasp_in_clutter/core/scene/scene.h"

namespace gic
{

struct RandomSceneOptions
{
  int other_objects = 15;  // the paper: 15 objects besides the target (make_scene, experiment --objects)
  // Footnote ranges (uniform).
  double box_extent_min = 0.03, box_extent_max = 0.05;
  double box_height_min = 0.036, box_height_max = 0.04;
  double cylinder_radius_min = 0.035, cylinder_radius_max = 0.04;
  double cylinder_height_min = 0.04, cylinder_height_max = 0.055;
  double mass_min = 0.2, mass_max = 0.8;
  double friction_min = 0.2, friction_max = 0.6;
  // "a Gaussian with a mean at the center of the table and a variance of
  // 0.01 m": we read 0.01 m as the standard deviation of x and of y (a variance
  // in m^2 of 0.01 would put the target a table-width away).
  double target_position_stddev = 0.01;
  // Our choices, not the paper's: objects keep this gap between footprints
  // so that no two start in contact, and their footprints stay this far
  // inside the table's edge.
  double clearance = 0.003;
  double edge_margin = 0.01;
  // Keep this distance (footprint to the robot's fingertips' start line) clear
  // so that the first action does not start inside an object.
  double robot_clearance = 0.03;
  // Ours, after the paper's real-robot "difficult" scenes (the target behind
  // many closely packed objects): the target at the back of the table, and a
  // packed wall of `wall_rows` rows of the other objects across the robot's
  // way to it, `clearance` apart; the objects the wall does not take are
  // placed at random (make_scene --difficult, experiment --difficult).
  bool difficult = false;
  double difficult_target_y = 0.19;    // m, the target's mean y (the robot is at -y)
  double wall_front_y = -0.02;         // m, the wall's first row, nearest the robot
  double wall_row_pitch = 0.09;        // m, between the rows' centre lines
  int wall_rows = 2;
  double wall_half_width = 0.18;       // m: the wall spans |x - target x| <= this
};

// The target is objects[0], named "target"; the others object_1..object_N.
// With options.difficult, the wall's objects come first after the target.
// Throws std::runtime_error, saying how many it placed, if the objects do not
// fit (each gets 10000 tries at a free spot; about 40 fit on the paper's
// table).
Scene makeRandomScene(std::uint64_t seed, const RandomSceneOptions& options = {});

}  // namespace gic

// Parameters of the cost (Eq. 2), PBSTO (Alg. 1), OR (Alg. 2), NR (Alg. 3)
// and the executors, read from config/planner.yaml. The paper's values are
// the defaults; the ones it leaves open are marked "ours".
#pragma once

#include <Eigen/Core>
#include <string>

namespace gic {

struct CostWeights {
  double w_g = 10000.0;  // goal
  double w_phi = 1.0;    // angle relative to distance inside c_g
  double w_e = 1.0;      // edge
  double k = 1000.0;     // edge exponent [1/m]
  double w_a = 0.1;      // acceleration
  double w_d = 800.0;    // disturbance
  // Ours: the safe zone is the table shrunk by this margin on every side [m].
  double safe_zone_margin = 0.05;
};

struct PbstoOptions {
  int samples = 8;                // K
  // nu = 0.008 is PBSTO's "sampling variance"; unlike the scene noise we take
  // it as a variance (std 0.0894 m/s or rad/s): measured, it beats 0.008 as a
  // standard deviation (README, "Choices").
  double sampling_stddev = 0.0894;
  // Ours: nu is scaled per component (x, y, rotation, gripper rate). The
  // gripper is not explored: it stays open on the way and closes at the end.
  Eigen::Vector4d noise_scale = Eigen::Vector4d(1.0, 1.0, 1.0, 0.0);
  double cost_threshold = 500.0;  // C_thresh, ours (see Pbsto::reachesGoal)
  int min_steps = 2;              // n_min
  double control_duration = 1.0;  // Delta_t [s]
  int threads = 0;                // 0: one per core
};

struct ReplanOptions {
  int many_iterations = 50;          // ManyIter
  int few_iterations = 1;            // FewIter (OR)
  double state_deviation_threshold = 0.5;  // SD_thresh
  int initial_actions = 6;           // initial straight line
  double initial_speed = 0.04;       // m/s
  double time_limit = 900.0;         // s of planning wall time + executed robot time
  double close_duration = 2.0;       // ours: closing the gripper at the end [s]
  double close_rate = -0.1;          // ours: opening rate while closing [m/s]
  double close_advance_speed = 0.0;  // ours: forward along the fingers while closing [m/s]
};

struct PlannerOptions {
  CostWeights cost;
  PbstoOptions pbsto;
  ReplanOptions replan;
};

// Throws InputError naming the file and the field.
PlannerOptions loadPlannerOptions(const std::string& path);

}  // namespace gic

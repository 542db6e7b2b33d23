# The planner (include/grasp_in_clutter/core/planner_options.h). Paper values
# unless marked "ours"; the paper is Agboh & Dogar, Humanoids 2018.
cost:                    # Eq. (2)
  w_g: 10000
  w_phi: 1.0
  w_e: 1.0
  k: 1000
  w_a: 0.1
  w_d: 800
  safe_zone_margin: 0.05 # ours [m]: the safe zone is the table shrunk by 5 cm
pbsto:                   # Alg. 1
  samples: 8             # K
  sampling_stddev: 0.0894 # sqrt(nu), nu = 0.008 read as a VARIANCE (README: 85% vs 70% success at high)
  noise_scale: [1.0, 1.0, 1.0, 0.0]  # ours: per (x, y, rotation, gripper); the gripper stays open
  cost_threshold: 500    # ours: C_thresh; success also needs the target in the pre-grasp region (src/core/pbsto.cpp)
  min_steps: 2           # n_min
  control_duration: 1.0  # Delta_t [s]
  threads: 0             # 0 = one per core; results do not depend on it
replan:                  # Alg. 2 and 3
  many_iterations: 50
  few_iterations: 1
  state_deviation_threshold: 0.5  # SD_thresh (see src/core/state_deviation.cpp for the norm)
  initial_actions: 6
  initial_speed: 0.04    # m/s
  time_limit: 900        # s: planning wall time + executed robot time
  close_duration: 2.0    # ours [s]: fingers at 0.05 m/s close 0.12 m onto a 3 cm box in 0.9 s
  close_rate: -0.1       # ours [m/s] of opening
  close_advance_speed: 0.0   # ours [m/s]: forward along the fingers while closing; 0.02 did not grasp more in the study (README)

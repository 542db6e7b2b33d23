cost:
  w_g: 10000
  w_phi: 1.0
  w_e: 1.0
  k: 1000
  w_a: 0.1
  w_d: 800
  safe_zone_margin: 0.05
  w_clear: 0
  w_target: 0
  w_before: 0
approach:
  angles_deg: []
  via_distance: 0.1
  avoid_failed_deg: 0
  prefer_clear: false
  clear_along_approach: false
goal:
  clear_between_fingers: false
feasibility:
  reject_unsafe: false
  backoff_distance: 0.05
  backoff_iterations: 10
  backoff_clear_distance: 0
  stuck_replans: 0
  push_limit: 0
  clear_before_target: false
  clear_attempts: 0
  clear_reach: 0
  clear_once_per_side: false
  clear_repeat_distance: 0
  clear_repeat_turn_deg: 10
  clear_needs_open_side: false
  clear_when_off_course: false
  stuck_plan_in_place: false
robust:
  worlds: 3
  candidates: 2
  aggregate: mean
pbsto:
  samples: 8
  update: best
  weight_sharpness: 10
  sampling_stddev: 0.0894
  noise_scale:
  - 1.0
  - 1.0
  - 1.0
  - 0.0
  fine_samples: 0
  fine_scale: 0.1
  settle_time: 0.0
  settle_overlap_depth: 0.0
  max_speed: 0.0
  cost_threshold: 500
  min_steps: 2
  control_duration: 1.0
  threads: 0
replan:
  many_iterations: 50
  few_iterations: 1
  fresh_line: false
  state_deviation_threshold: 0.5
  initial_actions: 6
  initial_speed: 0.04
  line_to_goal: false
  warm_start_to_goal: false
  time_limit: 900
  close_duration: 2.0
  close_rate: -0.1
  close_advance_speed: 0.0
  close_turns_deg: []
  grasp_attempts: 1
  charge_per_rollout_action: 0.0024
  overlap: false
  overlap_lead: 0.3
  overlap_velocity_window: 0.05
  velocity_window: 0.0

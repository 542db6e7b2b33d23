# The planner (include/grasp_in_clutter/core/planning/planner_options.h). Paper values
# unless marked "ours"; the paper is Agboh & Dogar, Humanoids 2018.
cost:                    # Eq. (2)
  w_g: 10000
  w_phi: 1.0
  w_e: 1.0
  k: 1000
  w_a: 0.1
  w_d: 800
  safe_zone_margin: 0.05 # ours [m]: the safe zone is the table shrunk by 5 cm
  w_clear: 100000        # ours: other objects reaching between the fingers at x_n, per m^2 of depth^2 (0 = the paper)
  w_target: 10000        # ours: the target's squared displacement over a rollout [1/m^2] (0 = the paper)
  w_before: 0          # ours: per predicted action end with another object in line before the target (what clear_before_target backs off from) (0 = the paper)
approach:                # ours: initial sequences besides the paper's straight line (Alg. 2 line 2, Alg. 3 line 3, a plan afresh)
  angles_deg: [-30, 30, -60, 60]   # each arrives turned by this from the straight line, via a point behind the goal pose ([] = the paper)
  via_distance: 0.10     # m behind the goal pose, on the final heading
  avoid_failed_deg: 20   # ours: a plan afresh leaves out sequences arriving this close to where the run backed off from clutter before the target; all left out: go through it (0 = off)
  prefer_clear: true     # ours: once the run has backed off from clutter before the target, a plan afresh also leaves out the sides whose goal pose, nothing moved, has another object in line before the target; none clear: as without (false = off)
  clear_along_approach: false # ours: that test covers the approach's last straight stretch, every cm from where the target comes within feasibility.clear_reach of the tips to the goal pose (false = the goal pose only)
goal:                    # ours: "the target in the gripper" (Alg. 1 lines 2, 8; Alg. 2 line 8; a run's end)
  clear_between_fingers: false  # also no other object between the fingers (docs/notebook/levers.md, "What failed in the old study, and why")
feasibility:             # ours: plans that predict what the task forbids
  reject_unsafe: true    # a rollout predicting an object off the table or the target toppled is never chosen
  backoff_distance: 0.05 # m: when no candidate is safe, back off this far along the heading in one action,
  backoff_iterations: 10 #    then plan with this many iterations from a fresh straight line
  backoff_clear_distance: 0.15  # m: > 0, a back-off goes on until no other object is between the fingers, at most this far (0 = off)
  stuck_replans: 10       # OR: after this many re-plans in a row that do not reach the goal, back off and plan afresh too (0 = off)
  push_limit: 0            # OR: m; the target moved farther in one action without reaching the pre-grasp region: back off and plan afresh too (0 = off)
  clear_before_target: true  # another object between the fingers in line before the target: back off past it and plan afresh (OR after each action, NR before each plan)
  clear_attempts: 0       # at most this many of those back-offs in a run, then on through the clutter (0 = no limit)
  clear_reach: 0.03       # the target counts for it within this far past the fingertips [m] (0 = it must be between the fingers)
  clear_target_margin: 0.01  # ours [m]: the target is taken this much narrower across the fingers for that test (its planning size is uncertain; 0 = as estimated)
  clear_once_per_side: false # met again on a side already backed off from (approach.avoid_failed_deg): go through (false = back off every time)
  clear_repeat_distance: 0  # m: a back-off from clutter from where an earlier one started (the gripper within this, the target within half) is not taken: go through (0 = off)
  clear_repeat_turn_deg: 10  # and the gripper turned less than this from it
  clear_needs_open_side: false # back off only when a side the plan afresh would offer is clear (approach.prefer_clear's test); none: go through (false = back off whenever clutter is before the target)
  clear_when_off_course: false # OR: look for it only after an action that leaves the plan in force off course (Alg. 2 lines 8-10), as NR looks only before a plan (false = after every action)
  stuck_plan_in_place: false # OR: stuck (stuck_replans) with nothing between the fingers: plan afresh from here with replan.many_iterations (false = back off first)
robust:                  # ours: robust rollouts (README, "What each lever buys")
  worlds: 0              # planning worlds drawn around the estimate with the level's noise; 0 = off
  candidates: 2          # the cheapest candidates of each iteration re-scored in them
  aggregate: mean        # mean or worst over the nominal and the drawn worlds
pbsto:                   # Alg. 1
  samples: 8             # K
  update: weighted       # lines 10-13: best (the paper: best of K) or weighted (ours: the cost-weighted mean competes too)
  weight_sharpness: 10   # ours: h of the weighted mean, exp(-h (C - C_min) / (C_max - C_min))
  sampling_stddev: 0.0894 # sqrt(nu), nu = 0.008 read as a VARIANCE (README: 85% vs 70% success at high)
  noise_scale: [1.0, 1.0, 1.0, 0.0]  # ours: per (x, y, rotation, gripper); the gripper stays open
  fine_samples: 0        # ours: of the K samples, this many perturb with sampling_stddev * fine_scale (0 = the paper)
  fine_scale: 0.1        # ours
  settle_time: 0.0       # ours [s]: the planning world settles this long from the observed state, robot still, before the rollouts (0 = the paper)
  settle_overlap_depth: 0.0 # ours [m]: with settle_time, settle only when bodies other than the table interpenetrate deeper than this at the observed poses (the estimated shapes overlap there; 0 = every call)
  max_speed: 0.0        # ours [m/s]: a sampled control's speed in the plane is at most this (0 = the actuators' 0.5 m/s per axis, the paper)
  cost_threshold: 500    # ours: C_thresh; success also needs the target in the pre-grasp region (src/core/planning/pbsto.cpp)
  min_steps: 2           # n_min
  control_duration: 1.0  # Delta_t [s]
  threads: 0             # 0 = one per core; results do not depend on it
replan:                  # Alg. 2 and 3
  many_iterations: 50
  few_iterations: 1
  fresh_line: true       # ours: OR re-plans also roll out a fresh straight line beside the warm start (false = the paper)
  state_deviation_threshold: 0.5  # SD_thresh (see src/core/planning/state_deviation.cpp for the norm)
  initial_actions: 6
  initial_speed: 0.04    # m/s
  line_to_goal: false    # ours: the straight line has as many actions as it needs to reach the target at initial_speed, at least initial_actions (false = the paper: six actions, 24 cm)
  warm_start_to_goal: false # ours, OR: line 11 appends as many straight steps as reach the target from the plan's predicted end, at most initial_actions (false = one step, the paper)
  time_limit: 900        # s: planning wall time + executed robot time
  close_duration: 2.0    # ours [s]: fingers at 0.05 m/s close 0.12 m onto a 3 cm box in 0.9 s
  close_rate: -0.1       # ours [m/s] of opening
  close_advance_speed: 0.0   # ours [m/s]: forward along the fingers while closing; 0.02 did not grasp more in the study (README)
  close_turns_deg: []    # ours: before closing, predict the closing here and after turning about the target by these angles; turn to the first that holds ([] = the paper)
  grasp_attempts: 2      # ours: closings before NOT_HELD; between them: re-open, back off, plan again
  charge_per_rollout_action: 0.0024  # ours [s]: planning charged to time_limit per simulated rollout action (bench_planner seconds_per_rollout_action), not by wall time: a study gives the same outcomes on a busy machine. The planner nodelet always charges wall time.
  overlap: false         # ours (issue 10): re-plan from the predicted end of the running action while it runs (README, "Overlapped re-planning"); false: Alg. 2, the robot waits
  overlap_lead: 0.3      # ours [s]: observe and start the re-plan this long before the action ends; a re-plan charged longer than this is late
  overlap_velocity_window: 0.05  # ours [s]: the prediction starts with the velocities of the poses' change over this window before the lead point, as the world ran it (the study: whole 20 ms steps, 60 ms here) (0 = from rest)
  velocity_window: 0.0    # ours [s], OR and NR: every plan from an observed state starts with the velocities of the poses' change over this last window of the action, as the world ran it (the study: whole 20 ms steps) (0 = from rest, the paper)

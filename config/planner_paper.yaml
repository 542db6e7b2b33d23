# The paper's algorithm (Agboh & Dogar, Humanoids 2018): the shipped planner
# with every lever of ours switched off. The cost of Eq. (2) alone, the
# pre-grasp region as the goal, one straight line as the initial sequence,
# best-of-K, no feasibility check, one closing. The ablation starts from here
# (scripts/run_ablation.py; docs/notebook/levers.md says what each buys).
cost:
  w_clear: 0             # clutter between the fingers at x_n
  w_detour: 0            # c_g's distance round the clutter
approach:
  angles_deg: []         # approach paths beside the straight line
  avoid_failed_deg: 0    # a plan afresh avoids the sides that met clutter
feasibility:
  reject_unsafe: false   # a rollout predicting a drop or a toppled target is never chosen
  backoff_clear_distance: 0  # a back-off goes on until the fingers are clear
  stuck_replans: 0       # OR backs off after this many re-plans that miss the goal
  clear_before_target: false # back off from clutter before the target
pbsto:
  update: best           # the weighted mean competes with the best of K
  freeze_margin: 0       # objects out of reach frozen in a rollout
replan:
  fresh_line: false      # a fresh straight line beside line 11's warm start
  grasp_attempts: 1      # closings before NOT_HELD
  size_growth: 0         # the planning world's sizes learnt from the actions

# The ROS stack's own planner choices (the planner nodelet's ~stack_config).
# The nodelet loads this file first and its ~planner_config
# (config/planner.yaml) over it, so a key set there wins. The study
# (experiment) does not read this file.
replan:
  overlap: true                  # OR re-plans while the action runs: on the robot the base never waits for a plan
  charge_per_rollout_action: 0   # planning costs the goal's time budget the wall time it takes

# The shipped planner, but quicker to back off, for the scene that backs off
# (test/data/clutter_before_target.yaml; test/ros/backoff.test, busy.test):
# clutter between the fingers counts with the target up to 10 cm past the
# fingertips (feasibility.clear_reach, 3 cm shipped), and two re-plans in a
# row that miss the goal back off too (feasibility.stuck_replans, 10 shipped).
feasibility:
  clear_reach: 0.1
  stuck_replans: 2

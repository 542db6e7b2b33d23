# The shipped planner, but quicker to back off, for the scene that backs off
# (test/data/clutter_before_target.yaml; test/ros/backoff.test, busy.test):
# two re-plans in a row that miss the goal back off (feasibility.stuck_replans,
# 10 shipped). The tests also jam the gripper, so the first grasp is not held
# and the run backs off from it.
feasibility:
  stuck_replans: 2

# The shipped planner, but backing off after every second re-plan in a row
# that misses the goal (feasibility.stuck_replans, 10 shipped): a goal then
# backs off and plans afresh whatever the timing of the run
# (test/ros/backoff.test).
feasibility:
  stuck_replans: 2

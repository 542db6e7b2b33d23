# The shipped planner as the ROS stack runs it: OR re-plans while each action
# runs, and plans afresh while each back-off runs (replan.overlap; the planner
# nodelet's ~overlap is true by default). Every other key is config/planner.yaml's.
# In the study (experiment --planner-config config/planner_overlap.yaml) an
# overlapped plan is charged nothing to the run's time, and one whose charged
# time is over its lead is late (docs/planner.md, "Overlapped re-planning").
replan:
  overlap: true

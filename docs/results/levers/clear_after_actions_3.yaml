# config/planner_overlap.yaml with OR not looking for clutter before the target
# for 3 actions after a fresh plan that followed a back-off from clutter.
replan:
  overlap: true
feasibility:
  clear_after_actions: 3

# OR on the dense table at high (docs/notebook/dense_clutter.md, "three back-off levers"); on top of config/planner.yaml
replan:
  overlap: true
feasibility:
  clear_before_target: false

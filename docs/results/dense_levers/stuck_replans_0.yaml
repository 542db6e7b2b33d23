# OR on the dense table at high (docs/notebook/dense_clutter.md, "three back-off levers"); on top of config/planner.yaml
replan:
  overlap: true
feasibility:
  stuck_replans: 0

# OR on the dense table at high (docs/notebook/dense_clutter.md, "four levers on the dense time-outs"); on top of config/planner.yaml
replan:
  overlap: true
feasibility:
  stuck_replans: 0

# OR on the dense table at high (docs/notebook/dense_clutter.md, "Why the dense time-outs back off, by rule"); on top of config/planner.yaml
replan:
  overlap: true
approach:
  avoid_failed_deg: 40

# OR on the dense table at high (docs/notebook/dense_clutter.md, "Why the dense time-outs back off, by rule"); on top of config/planner.yaml
# feasibility.stuck_progress exists only in docs/notebook/patches/dense_levers_5a19e40.patch (never on main); main refuses the key
replan:
  overlap: true
feasibility:
  stuck_progress: 0.05

# OR on the dense table at high (docs/notebook/dense_clutter.md, "Why the dense time-outs back off, by rule"); on top of config/planner.yaml
# replan.fresh_line_avoids_failed exists only in docs/notebook/patches/dense_levers_5a19e40.patch (never on main); main refuses the key
replan:
  overlap: true
  fresh_line_avoids_failed: true

# OR on the dense table at high (docs/notebook/dense_clutter.md, "four levers on the dense time-outs"); on top of config/planner.yaml
# feasibility.clear_attempts exists only on branch clear_attempts (976b785, never on main); main refuses the key
replan:
  overlap: true
feasibility:
  clear_attempts: 3

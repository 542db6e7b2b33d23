# OR on the dense table at high (docs/notebook/dense_clutter.md, "four levers on the dense time-outs"); on top of config/planner.yaml
# cost.w_before exists only on branch w_before_dense (b9a54ce, never on main; removed from main after 9d9770b); main refuses the key
replan:
  overlap: true
cost:
  w_before: 1000

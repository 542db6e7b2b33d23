# OR on the dense table at high (docs/notebook/dense_clutter.md, "Robust rollouts on the dense table"); on top of config/planner.yaml
# robust.worlds exists only in docs/notebook/patches/robust_worlds_f8dec6c.patch (never on main after 9d9770b); main refuses the key
replan:
  overlap: true
robust:
  worlds: 3
  candidates: 2

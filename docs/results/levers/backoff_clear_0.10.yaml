# OR on scenes 0-99 at medium and high, build 4789233 (docs/notebook/elapsed.md, "Tried: a shorter way back"); on top of config/planner.yaml
replan:
  overlap: true
feasibility:
  backoff_clear_distance: 0.10

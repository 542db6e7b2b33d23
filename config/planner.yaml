# The planner: what a user tunes. Every key is optional; a key left out keeps
# the shipped value (include/grasp_in_clutter/core/planning/planner_options.h,
# where every setting is listed and explained; docs/planner.md says why each
# value). An unknown key is an error naming this file and the key.
# config/planner_paper.yaml is the paper's algorithm (Agboh & Dogar, Humanoids 2018).
pbsto:                   # Alg. 1
  samples: 8             # K, rolled out in parallel
  freeze_margin: 0.03    # m: a rollout freezes the objects farther than this from every moving body (0 = simulate all)
replan:                  # Alg. 2 and 3
  many_iterations: 50    # ManyIter: the initial plan
  few_iterations: 1      # FewIter: each re-plan of OR
  time_limit: 900        # s of planning + robot time a goal may take (a goal's own time_limit wins)
  overlap_lead: 0.3      # s before an action ends its overlapped re-plan starts (ROS stack; a longer one is late), the least lead
  overlap_lead_max: 0.6  # s: the most; in between, twice the recent re-plans' p95 (overlap_lead_factor)

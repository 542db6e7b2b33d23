# An execution world with physics unlike the planner's (experiment
# --execution-world-config, sim.launch execution_world_config): an overlay
# of only what differs from the planner's world (--world-config,
# config/world.yaml), which gives the rest. The planner keeps its own.
physics:
  timestep: 0.005          # s: 4 x finer than the planner's 0.02
  # Stiffer contacts than the planner's 0.05 s; at 0.01 s (2 x the step, the
  # stiffest MuJoCo allows) resting cylinders tumble over on their own
  # (docs/notebook/execution_physics.md).
  contact_timeconst: 0.02
  table_friction: 0.2      # twice the planner's

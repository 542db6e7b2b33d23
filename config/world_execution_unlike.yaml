# An execution world with physics unlike the planner's (experiment
# --execution-world-config, sim.launch execution_world_config): a 4x finer
# time step, stiffer contacts and twice the table's friction; the rest as
# config/world.yaml. The planner keeps config/world.yaml. README, "Physics
# unlike the planner's".
physics:
  timestep: 0.005         # s: 4 x finer than the planner's 0.02
  solver_iterations: 20
  solver_tolerance: 1.0e-8
  # stiffer contacts than the planner's 0.05 s; at 0.01 s (2 x the step, the
  # stiffest MuJoCo allows) resting cylinders tumble over on their own
  # (docs/study.md, "Physics unlike the planner's")
  contact_timeconst: 0.02
  multiccd: true        # several contacts per convex pair: cylinders stand still
  table_friction: 0.2   # twice the planner's
  # The most the velocity servos (models/robot.xml) push with. Without a limit
  # a blocked servo pushes with its damping times the command (100 N m about
  # the vertical at 0.5 rad/s), which throws objects wedged against a finger.
  # 28 N m, about what a UR5 wrist joint is rated for, ends the throws and
  # leaves ordinary pushes alone; a limit on x and y made more throws
  # (count_throws; docs/notebook/levers.md, "The servos"). 0 = no limit.
  servo_torque_limit: 28    # N m, the rotation
  servo_force_limit: 0      # N, x and y
  # MuJoCo 2.2's contact and constraint buffers are fixed in size: sized per
  # object (mjcf.h, contactBuffers), 3 x the 3.6 contacts per object a step of
  # a 16-object scene has on average (bench_world --stages), so that a full
  # table never overflows them (a 30-object scene: test_world's DenseScenes).
  contacts_per_object: 12
  max_object_speed: 1.5 # m/s: faster is a contact glitch (fingers squeezing an object eject it at 1.6-3 m/s; pushes stay below 1 m/s), reported as a physics problem
regions:
  pregrasp_half_length: 0.02   # m, along the fingers, around the grasp_point site (a target nearer the tips slips out when closing)
  pregrasp_half_width: 0.02    # m, across the fingers
  pregrasp_max_tilt: 0.35      # rad (20 deg): a tilted target is not graspable
  off_table_drop: 0.02         # m below the table top
  topple_tilt: 0.785           # rad (45 deg)

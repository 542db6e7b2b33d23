# The MuJoCo world and the task's predicates (include/grasp_in_clutter/core/physics/world_options.h).
# None of these values is in the paper; each is a choice, tested in test/core/physics/test_world.cpp.
physics:
  # 20 ms (50 steps per 1 s action): half the planner's rollout cost of 10 ms, and
  # still objects at rest drift < 1 mm in 10 s and the 60 s random-control run
  # shows no warning or NaN (test/core/physics/test_physics.cpp), with contact_timeconst 0.05.
  timestep: 0.02
  solver_iterations: 20
  solver_tolerance: 1.0e-8
  contact_timeconst: 0.05   # s; at 2 x timestep (the least MuJoCo allows) resting cylinders creep
  multiccd: true        # several contacts per convex pair: cylinders stand still
  table_friction: 0.1   # objects have contact priority: their own friction applies
  # The most the velocity servos (models/robot.xml) push with. Without a limit
  # a blocked servo pushes with its damping times the command (100 N m about
  # the vertical at 0.5 rad/s, 1000 N along x at 0.1 m/s), which throws
  # objects wedged against a finger or the palm. 28 N m is about what a UR5
  # wrist joint is rated for, 200 N about what a UR5 arm pushes with; both
  # leave ordinary pushes alone (pushing 24 objects takes about 60 N) and
  # end the throws of dense tables (count_throws --objects 24: 11 of 100
  # scenes throw with the rotation limit alone, none with both;
  # docs/notebook/execution_physics.md). 0 = no limit.
  servo_torque_limit: 28    # N m, the rotation
  servo_force_limit: 200    # N, x and y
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

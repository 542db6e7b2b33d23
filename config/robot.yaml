# The real robot's fixed geometry and the base's limits (shared by the
# base controller, the state estimator and the simulated world; the study's
# execution world takes gripper_in_base, limits and task_limits from it:
# experiment --robot-config).
# gripper_in_base: where the UR5 holds the gripper's palm centre in the
# Ridgeback's base frame, and the gripper's heading relative to the base.
# Measure it on your robot; these are the values the simulation uses.
# Measured from base_link, the frame whose body twist the Ridgeback's
# controller takes on /cmd_vel.
gripper_in_base: {x: 0.8, y: 0.0, yaw: 0.0}
# base_link's planar pose in the frame of the base's mocap rigid body (its
# pivot sits where the markers are, not at base_link). Measure yours: with the
# base at rest, base_link's pose in the mocap frame (from the Ridgeback's URDF
# and a tape) against the rigid body's. These are what the emulator uses.
base_link_in_body: {x: -0.25, y: 0.05, yaw: 0.0}
# The Ridgeback's own limits (ridgeback_control/config/control.yaml).
limits: {max_linear: 1.1, max_linear_accel: 2.5, max_angular: 2.0, max_angular_accel: 1.0}
# The task's caps, below the hardware's: reaching into clutter needs no more.
# When either bites, the whole twist is scaled, so the gripper keeps its path.
# The planner's rollouts apply these limits as the base does, so its plans
# stay within them.
task_limits: {max_linear: 0.5, max_angular: 1.0}
cmd_timeout: 0.25   # s: zero twist when no command came for this long (as the Ridgeback's controller)
# The pose the UR5 holds the gripper in (arm_monitor): /joint_states must stay
# within `tolerance` of these positions and the UR program must run, or the
# arm monitor presses the e-stop. Read them off /joint_states with the arm in
# its hold pose (rostopic echo -n 1 /joint_states); these are placeholders.
arm_hold:
  joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
  positions: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
  tolerance: 0.02   # rad: about 2 cm at the gripper on a 1 m reach
  timeout: 0.5      # s without joint states: a fault (a CB3 UR5's driver publishes them at 125 Hz, an e-Series at 500 Hz)
# The Robotiq 2F-140 through its driver (robotiq_adapter): the opening in
# metres to the position byte rPR and back (0 open, 255 closed).
robotiq:
  max_opening: 0.14      # m at open_byte
  open_byte: 0
  closed_byte: 255
  speed: 80              # rSP: about 100 mm/s, the model's opening speed
  force: 10              # rFR: near the lowest, as the model assumes (it pushes objects, it does not crush them)
  min_write_period: 0.1  # s: commands written on change, at most 10 Hz (the driver sends the latest once a loop, about 2.2 Hz)
  resend_after: 1.0      # s: a command the driver's status (gPR) does not echo by then is written again
  activation_timeout: 10.0  # s from the driver's first status to an active gripper, reset included; then the e-stop
  close_threshold: 0.003 # m: a request this far below the fingers is a closing: close fully, stop on the object

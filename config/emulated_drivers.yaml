# The emulated drivers' world (launch/emulated_drivers.launch): where the
# simulated OptiTrack's `world` frame has the table, and its pivots. The
# robot's geometry (base_link_in_body, arm_hold, robotiq) comes from
# config/robot.yaml, as on the robot.
mocap_frame: world
table_in_mocap: {x: 2.0, y: -1.0, z: 0.74, yaw: 0.5}   # a table 74 cm high, turned, in a room
table_body: table
pivot: top                 # markers on each object's top face, as config/mocap.yaml assumes
pivots: {}
mocap_rate: 120            # Hz, Motive's default
joint_states_rate: 125     # Hz: a CB3 UR5's (an e-Series publishes at 500 Hz)
# The Robotiq driver's RTU node (robotiq_emulator_nodelet.cpp): one loop reads
# and publishes the status, then writes the latest command. Measured on a real
# 2F over Modbus RTU (ros-industrial robotiq issue 201): the status at 2.19 Hz,
# the write taking about 0.4 s of each loop.
robotiq:
  loop_period: 0.456       # s: the status comes once a loop
  write_time: 0.4          # s: a command reaches the gripper this long after the status before it
  activation_time: 1.0     # s from the rising edge of rACT to gSTA 3 (the gripper's own; a guess)
  stall_time: 0.3          # s under 1 cm/s short of rPR: the fingers have met an object
emulate_arm: true

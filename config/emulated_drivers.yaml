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
joint_states_rate: 125     # Hz (the UR driver's is 500: enough for the arm monitor's 0.5 s timeout)
emulate_arm: true

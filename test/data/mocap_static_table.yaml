# config/mocap.yaml with the table at a fixed pose in world instead of a rigid body:
# where config/emulated_drivers.yaml puts it (test/ros/robot_z_up.test).
# The state estimator's rigid bodies. mocap_optitrack publishes
# /mocap_node/<rigid body>/pose, vrpn_client_ros /vrpn_client_node/<rigid
# body>/pose (robot.launch's mocap argument sets pose_topic). The objects come
# from the scene the estimator is given; an object's rigid body has the
# object's name unless it is renamed under rigid_bodies.
pose_topic: "mocap_node/{body}/pose"
robot_body: ridgeback
rigid_bodies: {}          # e.g. {target: cup_7, object_1: box_2}
# The table in the mocap frame (the drivers publish in `world`): a rigid body
# on the table, with its pivot at the table top's centre and its axes along
# the table's (x along the table's long side)...
table_body: ""
# ... or, with table_body "", a fixed pose measured once:
table_in_mocap: {frame: world, x: 2.0, y: -1.0, z: 0.74, yaw: 0.5}
# Where a rigid body's pivot sits in its object: top (the centre of its top
# face: markers on the lid, Motive's pivot at their centroid) or centre; a
# body's own entry under pivots ([x, y, z] m in the object's frame, from its
# centre) comes first. The table's rigid body uses its entry or the origin.
pivot: top
pivots: {}                # e.g. {target: [0.0, 0.01, 0.06]}
timeout: 0.25             # s without an accepted pose: the body is stale
max_jump: 0.10            # m between consecutive poses (plus 2 m/s x the gap)
rate: 50                  # Hz of /world_state
discovery_period: 2.0     # s between looks for rigid bodies config does not name (warned, never used)
position_noise: 0.0       # m: artificial x, y noise (paper: 0.005, 0.01, 0.015)

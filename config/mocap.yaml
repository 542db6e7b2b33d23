# The state estimator's rigid bodies (mocap_optitrack publishes
# /mocap_node/<rigid body>/pose). The objects come from the scene the
# estimator is given; an object's rigid body has the object's name unless
# it is renamed under rigid_bodies.
robot_body: ridgeback
rigid_bodies: {}          # e.g. {target: cup_7, object_1: box_2}
timeout: 0.25             # s without an accepted pose: the body is stale
max_jump: 0.10            # m between consecutive poses (plus 2 m/s x the gap)
rate: 50                  # Hz of /world_state
discovery_period: 2.0     # s between looks for rigid bodies config does not name (warned, never used)
position_noise: 0.0       # m: artificial x, y noise (paper: 0.005, 0.01, 0.015)

# The fused state x_t of the paper: the robot's joint values and every object.
Header header            # frame_id: the table frame
float64 robot_x          # gripper palm centre [m]
float64 robot_y
float64 robot_rotation   # [rad], 0 points the gripper along the table's +x
float64 gripper_opening  # [m]
bool robot_stale
ObjectState[] objects
string fault             # the state estimator's finding that makes this state unusable (an object not upright, naming it); empty when none

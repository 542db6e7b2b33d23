# The planner's 4-DOF command to the base controller: the velocity of the
# gripper's palm centre in the table frame and the rate of its opening
# (paper: u = (x_dot, y_dot, theta_dot, gripper_dot)). header.stamp is when it
# was sent; the base controller drops it after its cmd_timeout.
Header header
float64 x_dot          # m/s, table frame
float64 y_dot          # m/s
float64 rotation_dot   # rad/s
float64 opening_dot    # m/s

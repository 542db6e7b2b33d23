# One movable object on the table.
uint8 BOX=0
uint8 CYLINDER=1
string name
uint8 shape
float64[] dimensions     # box: extent_x, extent_y, height; cylinder: radius, height [m]
geometry_msgs/Pose pose  # in the table frame (table top at z = 0, centre at the origin)
bool stale               # no fresh measurement within the estimator's timeout
duration unseen_for      # time since the last accepted measurement
bool off_table

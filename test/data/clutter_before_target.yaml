# A scene that backs off (test/ros/backoff.test, busy.test): object_1 starts
# between the fingers with the target just past the fingertips behind it,
# and objects 2-4 stand around the target, so that most approaches meet
# clutter between the fingers before the target: with
# test/data/planner_backs_off.yaml OR backs off and plans afresh
# (feasibility.clear_before_target) in most runs; the test's jammed first
# closing makes sure of one fresh plan.
table: {size_x: 0.6, size_y: 0.6}
robot: {x: 0.0, y: -0.29, rotation: 1.5707963267948966, gripper: 0.12}
objects:
  - {name: target, shape: cylinder, radius: 0.037, height: 0.05, mass: 0.4, friction: 0.3,
     pose: {x: 0.0, y: -0.12, yaw: 0.0}}
  - {name: object_1, shape: box, extent_x: 0.04, extent_y: 0.035, height: 0.038, mass: 0.5,
     friction: 0.4, pose: {x: 0.0, y: -0.21, yaw: 0.3}}
  - {name: object_2, shape: cylinder, radius: 0.025, height: 0.06, mass: 0.4, friction: 0.4,
     pose: {x: -0.09, y: -0.14, yaw: 0.0}}
  - {name: object_3, shape: cylinder, radius: 0.025, height: 0.06, mass: 0.4, friction: 0.4,
     pose: {x: 0.09, y: -0.14, yaw: 0.0}}
  - {name: object_4, shape: box, extent_x: 0.04, extent_y: 0.04, height: 0.05, mass: 0.5, friction: 0.4,
     pose: {x: 0.0, y: -0.03, yaw: 0.0}}

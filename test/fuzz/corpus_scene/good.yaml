table: {size_x: 0.6, size_y: 0.6}
robot: {x: 0.0, y: -0.4, rotation: 1.5707963267948966, gripper: 0.12}
objects:
  - {name: target, shape: cylinder, radius: 0.037, height: 0.05, mass: 0.4, friction: 0.3,
     pose: {x: 0.0, y: 0.0, yaw: 0.0}}
  - {name: object_1, shape: box, extent_x: 0.04, extent_y: 0.035, height: 0.038, mass: 0.5,
     friction: 0.4, pose: {x: 0.0, y: -0.1, yaw: 0.3}}

name: dubins_barriers
space: {type: dubins, bounds: {low: [0, 0], high: [20, 10]}, turning_radius: 0.75}
robot: {type: box, size: [1, 0.5]}
obstacles:
  - {type: box, center: [4, 3.5], size: [0.4, 7], yaw: 0}
  - {type: box, center: [4, 9.5], size: [0.4, 1], yaw: 0}
  - {type: box, center: [8, 0.5], size: [0.4, 1], yaw: 0}
  - {type: box, center: [8, 6.5], size: [0.4, 7], yaw: 0}
  - {type: box, center: [12, 3.5], size: [0.4, 7], yaw: 0}
  - {type: box, center: [12, 9.5], size: [0.4, 1], yaw: 0}
  - {type: box, center: [16, 0.5], size: [0.4, 1], yaw: 0}
  - {type: box, center: [16, 6.5], size: [0.4, 7], yaw: 0}
start: [1, 5, 0]
goal: [19, 5, 0]
motion_validation: certified
clearance: 0.025

name: maze_se2
space: {type: se2, bounds: {low: [0, 0], high: [18, 18]}}
robot: {type: box, size: [1, 0.5]}
obstacles:
  - {type: box, center: [3, 1.5], size: [3.3, 0.3], yaw: 1.57079632679}
  - {type: box, center: [3, 4.5], size: [3.3, 0.3], yaw: 1.57079632679}
  - {type: box, center: [3, 7.5], size: [3.3, 0.3], yaw: 1.57079632679}
  - {type: box, center: [3, 10.5], size: [3.3, 0.3], yaw: 1.57079632679}
  - {type: box, center: [1.5, 15], size: [3.3, 0.3], yaw: 0}
  - {type: box, center: [6, 4.5], size: [3.3, 0.3], yaw: 1.57079632679}
  - {type: box, center: [6, 7.5], size: [3.3, 0.3], yaw: 1.57079632679}
  - {type: box, center: [4.5, 12], size: [3.3, 0.3], yaw: 0}
  - {type: box, center: [6, 13.5], size: [3.3, 0.3], yaw: 1.57079632679}
  - {type: box, center: [7.5, 3], size: [3.3, 0.3], yaw: 0}
  - {type: box, center: [9, 4.5], size: [3.3, 0.3], yaw: 1.57079632679}
  - {type: box, center: [7.5, 9], size: [3.3, 0.3], yaw: 0}
  - {type: box, center: [9, 10.5], size: [3.3, 0.3], yaw: 1.57079632679}
  - {type: box, center: [7.5, 15], size: [3.3, 0.3], yaw: 0}
  - {type: box, center: [10.5, 3], size: [3.3, 0.3], yaw: 0}
  - {type: box, center: [12, 7.5], size: [3.3, 0.3], yaw: 1.57079632679}
  - {type: box, center: [10.5, 12], size: [3.3, 0.3], yaw: 0}
  - {type: box, center: [12, 13.5], size: [3.3, 0.3], yaw: 1.57079632679}
  - {type: box, center: [12, 16.5], size: [3.3, 0.3], yaw: 1.57079632679}
  - {type: box, center: [13.5, 3], size: [3.3, 0.3], yaw: 0}
  - {type: box, center: [13.5, 6], size: [3.3, 0.3], yaw: 0}
  - {type: box, center: [15, 10.5], size: [3.3, 0.3], yaw: 1.57079632679}
  - {type: box, center: [13.5, 12], size: [3.3, 0.3], yaw: 0}
  - {type: box, center: [15, 13.5], size: [3.3, 0.3], yaw: 1.57079632679}
  - {type: box, center: [16.5, 6], size: [3.3, 0.3], yaw: 0}
start: [1.5, 1.5, 0]
goal: [16.5, 16.5, 0]
motion_validation: discrete
clearance: 0.025

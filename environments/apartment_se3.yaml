name: apartment_se3
space: {type: se3, bounds: {low: [0, 0, 0], high: [12, 8, 2.6]}}
robot: {type: box, size: [1.2, 0.5, 0.9]}
obstacles:
  - {type: box, center: [4, 0.5, 1.3], size: [0.12, 1, 2.6], yaw: 0}
  - {type: box, center: [4, 5.2, 1.3], size: [0.12, 5.6, 2.6], yaw: 0}
  - {type: box, center: [4, 1.7, 2.35], size: [0.12, 1.4, 0.5], yaw: 0}
  - {type: box, center: [6.5, 4, 1.3], size: [5, 0.12, 2.6], yaw: 0}
  - {type: box, center: [11.2, 4, 1.3], size: [1.6, 0.12, 2.6], yaw: 0}
  - {type: box, center: [9.7, 4, 2.35], size: [1.4, 0.12, 0.5], yaw: 0}
  - {type: box, center: [8, 5, 1.3], size: [0.12, 2, 2.6], yaw: 0}
  - {type: box, center: [8, 7.7, 1.3], size: [0.12, 0.6, 2.6], yaw: 0}
  - {type: box, center: [8, 6.7, 2.35], size: [0.12, 1.4, 0.5], yaw: 0}
  - {type: box, center: [6, 1.85, 0.375], size: [1.6, 0.9, 0.75], yaw: 0}
  - {type: sphere, center: [6, 1.85, 2.1], radius: 0.3}
  - {type: box, center: [10.65, 0.55, 0.45], size: [2.3, 0.9, 0.9], yaw: 0}
  - {type: box, center: [0.4, 4, 1.1], size: [0.6, 2, 2.2], yaw: 0}
  - {type: mesh, file: apartment_sculpture.dae}
start: [2, 6, 0.6, 0, 0, 0, 1]
goal: [10.2, 6.4, 0.6, 0, 0, 0.707106781187, 0.707106781187]
motion_validation: certified
clearance: 0.025

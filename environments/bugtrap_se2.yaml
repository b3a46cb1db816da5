name: bugtrap_se2
space: {type: se2, bounds: {low: [0, 0], high: [20, 20]}}
robot: {type: mesh, file: car.dae}
obstacles:
  - {type: polygon, vertices: [[5, 5], [12, 5], [12, 15], [5, 15], [5, 14], [11, 14], [11, 6], [5, 6]]}
start: [9, 10, 3.14159265359]
goal: [17, 10, 0]
motion_validation: discrete
clearance: 0.025

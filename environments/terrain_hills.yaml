name: terrain_hills
space: {type: terrain, bounds: {low: [0, 0], high: [10, 10]}, surface: {type: gaussians, hills: [{center: [4, 6], sigma: 1.2, height: 2}, {center: [6.5, 3.5], sigma: 1.2, height: 2}, {center: [7.5, 7.5], sigma: 1, height: -1.5}]}}
robot: {type: point}
obstacles:
  []
start: [1, 1.5]
goal: [9, 8.5]
best_known: 11.9718601511
initial_path: terrain_hills.path
motion_validation: discrete
clearance: 0.01

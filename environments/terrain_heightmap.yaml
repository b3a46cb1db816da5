name: terrain_heightmap
space: {type: terrain, bounds: {low: [0, 0], high: [10, 10]}, surface: {type: heightmap, file: terrain_heightmap.csv, metres_per_pixel: 0.1, height_scale: 1}}
robot: {type: point}
obstacles:
  []
start: [1, 1]
goal: [9, 9]
best_known: 12.9989599402
initial_path: terrain_heightmap.path
motion_validation: discrete
clearance: 0.01

name: terrain_corrugated
space: {type: terrain, bounds: {low: [0, 0], high: [10, 10]}, surface: {type: corrugated, amplitude: 1, frequency: 3}}
robot: {type: point}
obstacles:
  []
start: [1, 1]
goal: [4, 9]
optimum: 10.3502242927
initial_path: terrain_corrugated.path
motion_validation: discrete
clearance: 0.01

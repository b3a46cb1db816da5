name: paper_r2
space: {type: r2, bounds: {low: [-1, -2], high: [5, 3]}}
robot: {type: point}
obstacles:
  []
start: [0, 0]
goal: [3.75, 0.75]
optimum: 3.82426463519
initial_path: paper_r2.path
motion_validation: exact
clearance: 0.006

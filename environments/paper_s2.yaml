name: paper_s2
space: {type: s2}
robot: {type: point}
obstacles:
  []
start: [3.14159265359, 1.57079632679]
goal: [0.55, 2.2]
optimum: 2.33126766331
initial_path: paper_s2.path
motion_validation: certified
clearance: 0.00314159265359

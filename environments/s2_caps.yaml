name: s2_caps
space: {type: s2}
robot: {type: disc, radius: 0.02}
obstacles:
  - {type: cap, center: [2.24287671368, 2.4570828355], radius: 0.35}
  - {type: cap, center: [2.65757133077, 1.78185475214], radius: 0.2}
  - {type: cap, center: [0.813795859189, 2.72635239273], radius: 0.25}
start: [3.14159265359, 1.57079632679]
goal: [0.55, 2.2]
motion_validation: certified
clearance: 0.002

name: s2_caps
space: {type: s2}
robot: {type: disc, radius: 0.02}
obstacles:
  - {type: cap, center: [0.1, 2], radius: 0.35}
  - {type: cap, center: [5.68318530718, 1.8], radius: 0.25}
  - {type: cap, center: [4.98318530718, 1.95], radius: 0.3}
  - {type: cap, center: [4.28318530718, 1.6], radius: 0.3}
start: [3.14159265359, 1.57079632679]
goal: [0.55, 2.2]
motion_validation: certified

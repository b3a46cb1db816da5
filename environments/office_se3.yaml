name: office_se3
space: {type: se3, bounds: {low: [0, 0, 0], high: [20, 12, 3]}}
robot: {type: box, size: [0.8, 0.5, 0.4]}
obstacles:
  - {type: box, center: [5, 0.5, 1.5], size: [0.15, 1, 3], yaw: 0}
  - {type: box, center: [5, 7.1, 1.5], size: [0.15, 9.8, 3], yaw: 0}
  - {type: box, center: [5, 1.6, 2.6], size: [0.15, 1.2, 0.8], yaw: 0}
  - {type: box, center: [10, 4.9, 1.5], size: [0.15, 9.8, 3], yaw: 0}
  - {type: box, center: [10, 11.5, 1.5], size: [0.15, 1, 3], yaw: 0}
  - {type: box, center: [10, 10.4, 2.6], size: [0.15, 1.2, 0.8], yaw: 0}
  - {type: box, center: [15, 0.5, 1.5], size: [0.15, 1, 3], yaw: 0}
  - {type: box, center: [15, 7.1, 1.5], size: [0.15, 9.8, 3], yaw: 0}
  - {type: box, center: [15, 1.6, 2.6], size: [0.15, 1.2, 0.8], yaw: 0}
  - {type: box, center: [1.57953714844, 7.4283199169, 0.75], size: [2, 0.1, 1.5], yaw: 0}
  - {type: box, center: [2.16411162265, 4.81577364628, 0.75], size: [0.1, 2, 1.5], yaw: 0}
  - {type: box, center: [2.98057876507, 8.62403235202, 0.75], size: [2, 0.1, 1.5], yaw: 0}
  - {type: box, center: [6.87027890568, 6.73857576491, 0.75], size: [2, 0.1, 1.5], yaw: 0}
  - {type: box, center: [8.29347336689, 8.53579890187, 0.75], size: [0.1, 2, 1.5], yaw: 0}
  - {type: box, center: [7.8435523125, 6.81051821998, 0.75], size: [2, 0.1, 1.5], yaw: 0}
  - {type: box, center: [12.5505794928, 3.57546086267, 0.75], size: [2, 0.1, 1.5], yaw: 0}
  - {type: box, center: [13.2690758033, 3.65883834815, 0.75], size: [0.1, 2, 1.5], yaw: 0}
  - {type: box, center: [13.4406130052, 7.58686176784, 0.75], size: [2, 0.1, 1.5], yaw: 0}
  - {type: box, center: [17.7145644025, 5.5640209358, 0.75], size: [2, 0.1, 1.5], yaw: 0}
  - {type: box, center: [17.5152722437, 6.20105180248, 0.75], size: [0.1, 2, 1.5], yaw: 0}
  - {type: box, center: [18.404796031, 8.00099620302, 0.75], size: [2, 0.1, 1.5], yaw: 0}
start: [1, 6, 1, 0, 0, 0, 1]
goal: [19, 6, 1, 0, 0, 0, 1]
motion_validation: certified
clearance: 0.02

# ompl_ext_stress --seed 7 (Reeds-Shepp world 7700021, run 20): an input whose third motion grazes a circle, valid
# at 8 times the resolution but not at 16; pursuit's taut path cuts it at 8. Regression data for LocalPursuit's
# final recheck.
name: stress_reedsshepp
space: {type: reedsshepp, bounds: {low: [0, 0], high: [10, 10]}, turning_radius: 1.37088524228}
robot: {type: box, size: [0.905039735003, 0.445968361936]}
obstacles:
  - {type: box, center: [1.04538273746, 5.61557285049], size: [0.296484585257, 1.46714351828], yaw: 1.99210139683}
  - {type: box, center: [6.3427230859, 9.18773614686], size: [0.796777361875, 1.2704964818], yaw: 0.568361446173}
  - {type: box, center: [2.88598979584, 3.3662489068], size: [0.806742880307, 1.44017146059], yaw: -0.212685893168}
  - {type: box, center: [2.83077665358, 8.05286449587], size: [0.66531550981, 0.917116072222], yaw: 0.795207851217}
  - {type: circle, center: [9.11580018279, 5.37812526931], radius: 0.43376880688}
  - {type: polygon, vertices: [[6.49159047497, 2.5800494094], [7.23889520548, 3.73734597555], [5.80102226384, 3.0556921758]]}
  - {type: box, center: [2.56857736726, 9.30003159499], size: [1.65830923471, 1.70427059921], yaw: 1.13176477665}
  - {type: box, center: [1.38159765376, 3.52876965685], size: [1.20770049154, 1.88944388161], yaw: -3.05474532454}
  - {type: circle, center: [5.96847704906, 4.27009892766], radius: 1.18449563721}
start: [7.44660879303, 4.8056038479, -1.48441140096]
goal: [5.15064351194, 1.26911805895, -1.56347456694]
motion_validation: discrete
initial_path: reedsshepp_graze.path

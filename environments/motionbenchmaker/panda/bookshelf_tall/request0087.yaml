max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.888642534173611
      - position: -1.288211111488043
        joint_name: panda_joint2
      - position: -1.069950775606202
        joint_name: panda_joint3
      - position: -1.490036094840552
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.206998890293425
      - joint_name: panda_joint6
        position: 2.401819611342315
      - joint_name: panda_joint7
        position: -1.592808078936697
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
group_name: panda_arm
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
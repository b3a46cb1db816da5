group_name: panda_arm
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
goal_constraints:
  - joint_constraints:
      - position: -0.7785685505104637
        joint_name: panda_joint1
      - position: 1.096471653884431
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.03401290652522507
      - joint_name: panda_joint4
        position: -1.197964836780227
      - position: -2.8973
        joint_name: panda_joint5
      - position: 2.40380504721868
        joint_name: panda_joint6
      - position: 0.63799723861127
        joint_name: panda_joint7
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
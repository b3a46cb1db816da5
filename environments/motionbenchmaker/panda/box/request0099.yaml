workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: -0.4895832732179395
        joint_name: panda_joint1
      - position: 1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.3846599539914978
      - position: -1.147365561924173
        joint_name: panda_joint4
      - position: -1.088353134545674
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.71221693073146
      - position: -0.3037482387584705
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
max_velocity_scaling_factor: 0
group_name: panda_arm
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -0.8865534219438305
        joint_name: panda_joint1
      - position: 1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.301374727107789
      - position: -1.290181836578304
        joint_name: panda_joint4
      - position: 2.597530047887237
        joint_name: panda_joint5
      - position: 2.480021662476767
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.2546196180592617
planner_id: BKPIECEGood
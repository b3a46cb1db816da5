max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
group_name: panda_arm
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.463648651816447
      - joint_name: panda_joint2
        position: -0.6053489769311053
      - joint_name: panda_joint3
        position: 2.788018689888832
      - position: -1.750538210159438
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.612161035170165
      - joint_name: panda_joint6
        position: 2.221864158420838
      - position: 1.351130229984394
        joint_name: panda_joint7
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
max_velocity_scaling_factor: 0
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
group_name: panda_arm
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
goal_constraints:
  - joint_constraints:
      - position: -1.590759074055548
        joint_name: panda_joint1
      - position: -1.636682638285239
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.371915883615186
      - joint_name: panda_joint4
        position: -1.254284513554789
      - position: 2.744845567108428
        joint_name: panda_joint5
      - position: 2.824962150472988
        joint_name: panda_joint6
      - position: 2.8973
        joint_name: panda_joint7
allowed_planning_time: 60
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
max_velocity_scaling_factor: 0
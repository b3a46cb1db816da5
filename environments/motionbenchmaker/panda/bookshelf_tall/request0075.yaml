num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.704565834740439
      - position: -0.8541037840605775
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -2.8973
      - position: -1.678472572333469
        joint_name: panda_joint4
      - position: 2.735674768691391
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.207209323654054
      - joint_name: panda_joint7
        position: 0.8554505866766818
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
group_name: panda_arm
allowed_planning_time: 60
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
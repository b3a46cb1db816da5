start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.830431426335446
      - joint_name: panda_joint2
        position: 1.642888745695017
      - joint_name: panda_joint3
        position: 1.301816347718505
      - position: -1.143724819241853
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.894827374203307
      - position: 2.362358402052295
        joint_name: panda_joint6
      - position: -0.3797741623536895
        joint_name: panda_joint7
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
group_name: panda_arm
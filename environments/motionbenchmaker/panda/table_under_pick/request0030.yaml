num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.9084870308224706
      - position: 0.6824459763799866
        joint_name: panda_joint2
      - position: -0.2779309602260175
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.38393445602215
      - joint_name: panda_joint5
        position: -2.8973
      - joint_name: panda_joint6
        position: 2.672182189072215
      - joint_name: panda_joint7
        position: 0.741670925150565
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    position: [1.468052983981145, -1.731986866318176, -2.29325170598999, -1.14696513154969, 2.645872238076287, 2.177234319172349, 0.1508884397252421, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
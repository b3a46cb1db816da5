group_name: panda_arm
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.5256244896623101
      - joint_name: panda_joint2
        position: 1.7628
      - joint_name: panda_joint3
        position: 0.04512127098797297
      - joint_name: panda_joint4
        position: -0.9652038380253098
      - joint_name: panda_joint5
        position: -0.09138480117350833
      - joint_name: panda_joint6
        position: 2.721443894538687
      - joint_name: panda_joint7
        position: -0.6917789191525425
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
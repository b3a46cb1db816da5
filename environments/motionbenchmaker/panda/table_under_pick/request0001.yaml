num_planning_attempts: 2
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.591578857793795
      - joint_name: panda_joint2
        position: -1.707376195315788
      - joint_name: panda_joint3
        position: -1.027817405770607
      - position: -1.040064414915441
        joint_name: panda_joint4
      - position: 0.2026897400013632
        joint_name: panda_joint5
      - position: 3.743816877074496
        joint_name: panda_joint6
      - position: 1.642189515655314
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
group_name: panda_arm
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0.259545223334237, 1.7628, 1.047662098941416, -1.227360797299392, 2.419685742648223, 2.383341301579456, 0.08066880220773931, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 1.096057820518629
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.199491834744795
      - position: -1.251115644779314
        joint_name: panda_joint3
      - position: -1.034295441239347
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.739265122253033
      - position: 2.326156504425029
        joint_name: panda_joint6
      - position: 2.263695688208768
        joint_name: panda_joint7
planner_id: BKPIECEGood
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.445556614832447
      - position: 0.8290863119872038
        joint_name: panda_joint2
      - position: -0.5948250505478693
        joint_name: panda_joint3
      - position: -1.94906647475047
        joint_name: panda_joint4
      - position: -2.580982769383017
        joint_name: panda_joint5
      - position: 2.160627717493685
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.9231609978945072
group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
allowed_planning_time: 60
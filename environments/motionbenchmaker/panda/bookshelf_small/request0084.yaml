num_planning_attempts: 2
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.988951244972104
      - position: -0.8492493302212054
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.883531816003148
      - position: -0.8045029488141042
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -1.886738422685881
      - joint_name: panda_joint6
        position: 3.022551947776296
      - joint_name: panda_joint7
        position: -0.2808695500571035
group_name: panda_arm
planner_id: BKPIECEGood
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.306781437939828
      - joint_name: panda_joint2
        position: 1.20154760849072
      - joint_name: panda_joint3
        position: 1.935949824038277
      - position: -2.037725752552932
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.356802065087339
      - joint_name: panda_joint6
        position: 2.701378721308621
      - joint_name: panda_joint7
        position: -1.1044337252858
allowed_planning_time: 60
group_name: panda_arm
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
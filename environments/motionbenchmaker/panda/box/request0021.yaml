num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.209248447594067
      - position: 1.719816514591897
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.05703594454178302
      - position: -1.111004382709361
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 0.2059188799623496
      - joint_name: panda_joint6
        position: 2.819379788337998
      - joint_name: panda_joint7
        position: -1.048669942642061
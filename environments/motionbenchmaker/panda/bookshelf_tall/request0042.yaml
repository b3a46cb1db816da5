start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
group_name: panda_arm
max_velocity_scaling_factor: 0
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.642584036021473
      - position: -1.623351370271749
        joint_name: panda_joint2
      - position: 0.5051154695184867
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.137035170213564
      - joint_name: panda_joint5
        position: 2.897299896928908
      - position: 2.164944602408234
        joint_name: panda_joint6
      - position: -2.742239861484773
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
goal_constraints:
  - joint_constraints:
      - position: -2.6779208966759
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.624698250169044
      - joint_name: panda_joint3
        position: 2.89729975397044
      - position: -1.316899737089251
        joint_name: panda_joint4
      - position: 0.8778617798110064
        joint_name: panda_joint5
      - position: 2.819252204304056
        joint_name: panda_joint6
      - position: -1.240539214499604
        joint_name: panda_joint7
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60
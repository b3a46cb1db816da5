group_name: panda_arm
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
goal_constraints:
  - joint_constraints:
      - position: 1.377618767225329
        joint_name: panda_joint1
      - position: 1.301472584273404
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.5501806846569499
      - position: -0.9814653465321573
        joint_name: panda_joint4
      - position: -2.896048043878158
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.364191400812717
      - joint_name: panda_joint7
        position: 0.08205438974412593
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
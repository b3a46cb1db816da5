group_name: panda_arm
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.01656492121069
        joint_name: panda_joint1
      - position: 1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.1018222990077762
      - joint_name: panda_joint4
        position: -1.089164680928288
      - joint_name: panda_joint5
        position: -0.3547907981271317
      - position: 2.83043747351116
        joint_name: panda_joint6
      - position: -0.7586484734156496
        joint_name: panda_joint7
num_planning_attempts: 2
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
allowed_planning_time: 60
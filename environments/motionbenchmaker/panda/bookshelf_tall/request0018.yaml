max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: panda_arm
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -1.175016814824443
        joint_name: panda_joint1
      - position: 0.6662366906086854
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.0540672501473
      - joint_name: panda_joint4
        position: -1.624246029738723
      - joint_name: panda_joint5
        position: -2.854823935150621
      - position: 2.607913220280458
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.03209269174153077
num_planning_attempts: 2
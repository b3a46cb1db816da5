allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -0.64054758168495
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.562267218920671
      - joint_name: panda_joint3
        position: -2.217438879265047
      - position: -2.126541636121118
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.729784717876854
      - joint_name: panda_joint6
        position: 1.603773473875534
      - joint_name: panda_joint7
        position: 2.8973
group_name: panda_arm
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
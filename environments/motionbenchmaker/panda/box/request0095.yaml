max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.2623965089939395
      - position: 1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.5718421569825533
      - joint_name: panda_joint4
        position: -1.161476067431824
      - position: -1.298961962460002
        joint_name: panda_joint5
      - position: 2.559286833306895
        joint_name: panda_joint6
      - position: -0.4793566416044756
        joint_name: panda_joint7
allowed_planning_time: 60
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
group_name: panda_arm
num_planning_attempts: 2
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 0.853990890893781
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.7628
      - joint_name: panda_joint3
        position: 0.1387219901307513
      - joint_name: panda_joint4
        position: -0.9933285394846885
      - joint_name: panda_joint5
        position: -0.3453469524814425
      - position: 2.733651918585495
        joint_name: panda_joint6
      - position: -0.8121536221007917
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
group_name: panda_arm
max_acceleration_scaling_factor: 0
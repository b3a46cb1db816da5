num_planning_attempts: 2
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.2652044360841981
        joint_name: panda_joint1
      - position: 1.692854540192894
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.01870324702153061
      - position: -1.251449050892283
        joint_name: panda_joint4
      - position: 0.09866813835487522
        joint_name: panda_joint5
      - position: 2.955590938774469
        joint_name: panda_joint6
      - position: -0.9378907321569642
        joint_name: panda_joint7
allowed_planning_time: 60
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
group_name: panda_arm
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
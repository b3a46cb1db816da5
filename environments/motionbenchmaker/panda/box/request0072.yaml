goal_constraints:
  - joint_constraints:
      - position: -0.5747269513180089
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.7628
      - joint_name: panda_joint3
        position: -0.02141859461823096
      - position: -1.174436310393073
        joint_name: panda_joint4
      - position: 0.1308443743000546
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.932627579351554
      - position: -0.702238240084132
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
group_name: panda_arm
num_planning_attempts: 2
planner_id: BKPIECEGood
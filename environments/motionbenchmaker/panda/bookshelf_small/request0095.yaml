group_name: panda_arm
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 1.816405744854486
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.7811782782926728
      - joint_name: panda_joint3
        position: -2.028341228383994
      - position: -0.5961522569304412
        joint_name: panda_joint4
      - position: -0.1728963707333394
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.64345621670185
      - joint_name: panda_joint7
        position: -2.8973
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
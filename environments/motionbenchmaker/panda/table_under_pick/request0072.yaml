num_planning_attempts: 2
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [2.200674009027467, 1.7628, -1.020289953450288, -1.368467366311393, -2.075918508633841, 2.476061357306995, 1.282199210273155, 0.065, 0.065]
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: panda_arm
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.931851455277531
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.297847772131853
      - position: -1.318818969975342
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -0.8691550837549625
      - position: -2.745503651431398
        joint_name: panda_joint5
      - position: 3.131207546661616
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.594449804331331
max_acceleration_scaling_factor: 0
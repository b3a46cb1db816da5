planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 2.101844131311851
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.011633973995359
      - position: -0.664383127656016
        joint_name: panda_joint3
      - position: -1.128979347836949
        joint_name: panda_joint4
      - position: -2.597121712375453
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.753153951891353
      - joint_name: panda_joint7
        position: 0.8359729524170195
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.570489118690764
      - position: 1.708051983870092
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.1141945867376707
      - position: -1.123779167734339
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 0.3247251458623496
      - joint_name: panda_joint6
        position: 2.816031764656359
      - joint_name: panda_joint7
        position: -1.086559221713481
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
num_planning_attempts: 2
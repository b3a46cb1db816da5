group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 1.064409003711144
        joint_name: panda_joint1
      - position: 1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.1952947433513018
      - joint_name: panda_joint4
        position: -1.055470085686737
      - position: -0.5618695900830565
        joint_name: panda_joint5
      - position: 2.778130901606183
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.5737282741054517
allowed_planning_time: 60
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
group_name: panda_arm
num_planning_attempts: 2
planner_id: BKPIECEGood
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
goal_constraints:
  - joint_constraints:
      - position: -1.44944225357512
        joint_name: panda_joint1
      - position: -1.283704836757827
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.792129450202825
      - joint_name: panda_joint4
        position: -1.205420837235438
      - joint_name: panda_joint5
        position: 2.88397067646768
      - joint_name: panda_joint6
        position: 2.277587042177518
      - joint_name: panda_joint7
        position: 2.23558750484594
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
group_name: panda_arm
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -2.145690070203579
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.833006987851193
      - position: 2.576475921296729
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.19040445994667
      - position: -2.897298407314678
        joint_name: panda_joint5
      - position: 2.79654983318395
        joint_name: panda_joint6
      - position: 0.9669094748537533
        joint_name: panda_joint7
start_state:
  joint_state:
    position: [-1.819815376244568, -1.637821322366246, 2.311527032771573, -1.3884518805351, -2.402735276454272, 2.240535485127735, 1.319673631653099, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.1348107232602997
      - position: 1.647404537629145
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.2572513167271162
      - joint_name: panda_joint4
        position: -1.217694208613877
      - position: 0.7676136539277323
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.767516572465471
      - position: -0.8836556614638504
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]